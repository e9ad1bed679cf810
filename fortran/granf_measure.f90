!> Measurements (Eq. 4.5): per-species second moments of the velocities.
module granf_measure
  use granf_kinds, only: dp
  implicit none
  private
  public :: second_moments, trace_moments, kinetic_energy

contains

  !> m <V_k V_l> over the particles, ordered xx, yy, zz, xy, xz, yz.
  pure subroutine second_moments(v, mass, out)
    real(dp), intent(in), contiguous :: v(:, :)
    real(dp), intent(in) :: mass
    real(dp), intent(out) :: out(6)
    integer :: k
    real(dp) :: acc(6)
    acc = 0.0_dp
    do k = 1, size(v, 2)
      acc(1) = acc(1) + v(1, k) * v(1, k)
      acc(2) = acc(2) + v(2, k) * v(2, k)
      acc(3) = acc(3) + v(3, k) * v(3, k)
      acc(4) = acc(4) + v(1, k) * v(2, k)
      acc(5) = acc(5) + v(1, k) * v(3, k)
      acc(6) = acc(6) + v(2, k) * v(3, k)
    end do
    out = mass * acc / real(max(size(v, 2), 1), dp)
  end subroutine second_moments

  !> Only the temperature: m <V.V>/3 in each diagonal slot, zero off it
  !> (when no pressure component is observed).
  pure subroutine trace_moments(v, mass, out)
    real(dp), intent(in), contiguous :: v(:, :)
    real(dp), intent(in) :: mass
    real(dp), intent(out) :: out(6)
    integer :: k
    real(dp) :: acc
    acc = 0.0_dp
    do k = 1, size(v, 2)
      acc = acc + v(1, k) * v(1, k) + v(2, k) * v(2, k) + v(3, k) * v(3, k)
    end do
    out(1:3) = mass * acc / (3.0_dp * real(max(size(v, 2), 1), dp))
    out(4:6) = 0.0_dp
  end subroutine trace_moments

  pure function kinetic_energy(v, mass) result(e)
    real(dp), intent(in), contiguous :: v(:, :)
    real(dp), intent(in) :: mass
    real(dp) :: e
    e = 0.5_dp * mass * sum(v**2)
  end function kinetic_energy

end module granf_measure
