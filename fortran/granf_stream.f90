!> Free streaming in the local Lagrangian frame (Sec. IV): the inertial force
!> -m a.V turns V into V - a.V dt, a_kl = a delta_kx delta_ly; and the
!> thermostat that keeps the homogeneous cooling state at fixed T.
module granf_stream
  use granf_kinds, only: dp
  implicit none
  private
  public :: shear_stream, rescale_peculiar

contains

  pure subroutine shear_stream(v, shear_dt)
    real(dp), intent(inout) :: v(:, :)
    real(dp), intent(in) :: shear_dt      ! a dt
    v(1, :) = v(1, :) - shear_dt * v(2, :)
  end subroutine shear_stream

  !> Thermostat of the homogeneous cooling state: remove the mixture's mean
  !> velocity and scale the peculiar velocities to kinetic energy `target`.
  !> Collisions conserve the mean velocity but the scaling would amplify its
  !> round-off by sqrt(E0/E) every step (a growth exp(zeta t / 2)); removing
  !> it keeps the total momentum at round-off level for any run length.
  pure subroutine rescale_peculiar(v, n1, mass, target)
    real(dp), intent(inout) :: v(:, :)
    integer, intent(in) :: n1
    real(dp), intent(in) :: mass(2), target
    real(dp) :: p(3), u(3), total_mass, e, factor
    integer :: k, n
    n = size(v, 2)
    do k = 1, 3
      p(k) = mass(1) * sum(v(k, 1:n1)) + mass(2) * sum(v(k, n1 + 1:n))
    end do
    total_mass = mass(1) * n1 + mass(2) * (n - n1)
    u = p / total_mass
    do k = 1, n
      v(:, k) = v(:, k) - u
    end do
    e = 0.5_dp * (mass(1) * sum(v(:, 1:n1)**2) + mass(2) * sum(v(:, n1 + 1:n)**2))
    if (e > 0.0_dp) then
      factor = sqrt(target / e)
      v = factor * v
    end if
  end subroutine rescale_peculiar

end module granf_stream
