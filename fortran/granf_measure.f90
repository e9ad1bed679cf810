!> Measurements (Eq. 4.5): per-species second moments of the velocities.
module granf_measure
  use granf_kinds, only: dp
  implicit none
  private
  public :: second_moments, trace_moments, kinetic_energy

contains

  !> m <V_k V_l> over the particles, ordered xx, yy, zz, xy, xz, yz.
  !> In shear the stored velocities are u with V_x = u_x - strain u_y (the
  !> stream not yet applied, see granf_dsmc): the same pass applies it, so an
  !> anchor and a sample read the particles once. Four interleaved sets of
  !> sums (columns of acc) cut the chain of dependent additions of one to a
  !> quarter.
  pure subroutine second_moments(v, strain, mass, out)
    real(dp), intent(inout), contiguous :: v(:, :)
    real(dp), intent(in) :: strain, mass
    real(dp), intent(out) :: out(6)
    integer :: k, j, n, tail
    real(dp) :: acc(6, 0:3)
    n = size(v, 2)
    tail = n - mod(n, 4)
    acc = 0.0_dp
    do k = 1, tail, 4
      do j = 0, 3
        call accumulate(v(:, k + j), strain, acc(:, j))
      end do
    end do
    do k = tail + 1, n
      call accumulate(v(:, k), strain, acc(:, 0))
    end do
    out = mass * (acc(:, 0) + acc(:, 1) + acc(:, 2) + acc(:, 3)) / real(max(n, 1), dp)
  end subroutine second_moments

  pure subroutine accumulate(u, strain, acc)
    real(dp), intent(inout) :: u(3), acc(6)
    real(dp), intent(in) :: strain
    real(dp) :: x
    x = u(1) - strain * u(2)
    u(1) = x
    acc(1) = acc(1) + x * x
    acc(2) = acc(2) + u(2) * u(2)
    acc(3) = acc(3) + u(3) * u(3)
    acc(4) = acc(4) + x * u(2)
    acc(5) = acc(5) + x * u(3)
    acc(6) = acc(6) + u(2) * u(3)
  end subroutine accumulate

  !> Only the temperature: m <V.V>/3 in each diagonal slot, zero off it
  !> (when no pressure component is observed); the strain as above.
  pure subroutine trace_moments(v, strain, mass, out)
    real(dp), intent(inout), contiguous :: v(:, :)
    real(dp), intent(in) :: strain, mass
    real(dp), intent(out) :: out(6)
    integer :: k, n
    real(dp) :: a, b, x
    n = size(v, 2)
    a = 0.0_dp
    b = 0.0_dp
    do k = 1, n
      x = v(1, k) - strain * v(2, k)
      v(1, k) = x
      a = a + x * x
      b = b + (v(2, k) * v(2, k) + v(3, k) * v(3, k))
    end do
    out(1:3) = mass * (a + b) / (3.0_dp * real(max(n, 1), dp))
    out(4:6) = 0.0_dp
  end subroutine trace_moments

  pure function kinetic_energy(v, mass) result(e)
    real(dp), intent(in), contiguous :: v(:, :)
    real(dp), intent(in) :: mass
    real(dp) :: e
    e = 0.5_dp * mass * sum(v**2)
  end function kinetic_energy

end module granf_measure
