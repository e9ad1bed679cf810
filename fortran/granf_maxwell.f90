!> Maxwellian initial state of one species (Sec. IV, Eq. 4.2).
module granf_maxwell
  use granf_kinds, only: dp, i8
  use granf_rng, only: rng_normal_pair
  implicit none
  private
  public :: maxwellian_velocities

contains

  !> Velocities v(3, n) drawn from the Maxwellian at `temperature` for
  !> particles of `mass`, then shifted so the species' total momentum is zero,
  !> as the paper prescribes: V_k -> V_k - N^-1 sum_k V_k.
  pure subroutine maxwellian_velocities(s, mass, temperature, v)
    integer(i8), intent(inout) :: s(4)
    real(dp), intent(in) :: mass, temperature
    real(dp), intent(out) :: v(:, :)
    real(dp) :: width, z1, z2, mean(3)
    integer :: k, n, c, flat, next_flat

    n = size(v, 2)
    if (n == 0) return
    width = sqrt(temperature / mass)
    ! Fill the 3n components pairwise, in storage order.
    do flat = 0, 3 * n - 1, 2
      call rng_normal_pair(s, z1, z2)
      v(mod(flat, 3) + 1, flat / 3 + 1) = width * z1
      next_flat = flat + 1
      if (next_flat < 3 * n) v(mod(next_flat, 3) + 1, next_flat / 3 + 1) = width * z2
    end do
    do c = 1, 3
      mean(c) = sum(v(c, :)) / real(n, dp)
    end do
    do k = 1, n
      v(:, k) = v(:, k) - mean
    end do
  end subroutine maxwellian_velocities

end module granf_maxwell
