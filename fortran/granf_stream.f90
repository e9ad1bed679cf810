!> Free streaming in the local Lagrangian frame (Sec. IV): the inertial force
!> -m a.V turns V into V - a.V dt, a_kl = a delta_kx delta_ly; and the
!> velocity rescaling that keeps the homogeneous cooling state at fixed T.
module granf_stream
  use granf_kinds, only: dp
  implicit none
  private
  public :: shear_stream, rescale_velocities

contains

  pure subroutine shear_stream(v, shear_dt)
    real(dp), intent(inout) :: v(:, :)
    real(dp), intent(in) :: shear_dt      ! a dt
    v(1, :) = v(1, :) - shear_dt * v(2, :)
  end subroutine shear_stream

  pure subroutine rescale_velocities(v, factor)
    real(dp), intent(inout) :: v(:, :)
    real(dp), intent(in) :: factor
    v = factor * v
  end subroutine rescale_velocities

end module granf_stream
