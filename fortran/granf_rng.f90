!> xoshiro256** (Blackman & Vigna 2018), seeded through SplitMix64.
!>
!> The generator state is a 4-word array owned by the caller: every replica
!> carries its own, so a stream never depends on which thread advances it.
!> Replica r starts r jumps (2**128 draws each) after the seed's state, so the
!> streams of different replicas cannot overlap.
!> Unsigned 64-bit arithmetic is done on int64 with wrap-around (-fwrapv).
module granf_rng
  use granf_kinds, only: dp, i8, pi
  implicit none
  private
  public :: rng_seed, rng_next, rng_uniform, rng_normal_pair, rng_unit_vectors, rng_jump

  ! Hexadecimal constants of the reference implementation, as signed int64.
  integer(i8), parameter :: golden = -7046029254386353131_i8   ! 0x9e3779b97f4a7c15
  integer(i8), parameter :: mix1 = -4658895280553007687_i8     ! 0xbf58476d1ce4e5b9
  integer(i8), parameter :: mix2 = -7723592293110705685_i8     ! 0x94d049bb133111eb
  integer(i8), parameter :: jump_poly(4) = [1733541517147835066_i8, &   ! 0x180ec6d33cfd0aba
       -3051731464161248980_i8, -6244198995065845334_i8, &             ! 0xd5a61266f0c9392c, 0xa9582618e03fc9aa
       4155657270789760540_i8]                                         ! 0x39abdc4529b1661c
  real(dp), parameter :: two_m53 = 1.0_dp / 9007199254740992.0_dp   ! 2**-53
  real(dp), parameter :: two_m31 = 1.0_dp / 2147483648.0_dp          ! 2**-31
  integer(i8), parameter :: mask32 = 4294967295_i8

contains

  !> One SplitMix64 output; advances x.
  pure subroutine splitmix64(x, z)
    integer(i8), intent(inout) :: x
    integer(i8), intent(out) :: z
    x = x + golden
    z = x
    z = ieor(z, shiftr(z, 30)) * mix1
    z = ieor(z, shiftr(z, 27)) * mix2
    z = ieor(z, shiftr(z, 31))
  end subroutine splitmix64

  !> State of stream `replica` (0-based) for a 64-bit seed.
  pure subroutine rng_seed(seed, replica, s)
    integer(i8), intent(in) :: seed
    integer(i8), intent(in) :: replica
    integer(i8), intent(out) :: s(4)
    integer(i8) :: x, r
    integer :: k
    x = seed
    do k = 1, 4
      call splitmix64(x, s(k))
    end do
    do r = 1, replica
      call rng_jump(s)
    end do
  end subroutine rng_seed

  !> Next raw 64-bit output.
  pure subroutine rng_next(s, out)
    integer(i8), intent(inout) :: s(4)
    integer(i8), intent(out) :: out
    integer(i8) :: t
    out = ishftc(s(2) * 5_i8, 7) * 9_i8
    t = shiftl(s(2), 17)
    s(3) = ieor(s(3), s(1))
    s(4) = ieor(s(4), s(2))
    s(2) = ieor(s(2), s(3))
    s(1) = ieor(s(1), s(4))
    s(3) = ieor(s(3), t)
    s(4) = ishftc(s(4), 45)
  end subroutine rng_next

  !> Uniform double in [0, 1) from the top 53 bits.
  pure subroutine rng_uniform(s, u)
    integer(i8), intent(inout) :: s(4)
    real(dp), intent(out) :: u
    integer(i8) :: x
    call rng_next(s, x)
    u = real(shiftr(x, 11), dp) * two_m53
  end subroutine rng_uniform

  !> Two independent standard normal deviates (Box-Muller).
  pure subroutine rng_normal_pair(s, z1, z2)
    integer(i8), intent(inout) :: s(4)
    real(dp), intent(out) :: z1, z2
    real(dp) :: u1, u2, r
    call rng_uniform(s, u1)
    call rng_uniform(s, u2)
    r = sqrt(-2.0_dp * log(1.0_dp - u1))   ! 1 - u1 is in (0, 1]
    z1 = r * cos(2.0_dp * pi * u2)
    z2 = r * sin(2.0_dp * pi * u2)
  end subroutine rng_normal_pair

  !> size(e, 2) unit vectors uniform on the sphere (Marsaglia 1972): (a, b)
  !> uniform in the unit disc by rejection (acceptance pi/4), then
  !> (2a sqrt(1-q), 2b sqrt(1-q), 1-2q) with q = a^2 + b^2; no trigonometry.
  !> No data-dependent jump either: every trial point is stored and the write
  !> position moves on only when it lies in the disc, so the rejection costs
  !> no mispredicted branch; the square roots then run in a loop of their own.
  pure subroutine rng_unit_vectors(s, e)
    integer(i8), intent(inout) :: s(4)
    real(dp), intent(out) :: e(:, :)      ! (3, m)
    real(dp) :: a, b, q, root
    integer(i8) :: x
    integer :: j, m
    m = size(e, 2)
    j = 1
    do while (j <= m)
      ! (a, b) from the two 32-bit halves of one draw: an angular
      ! resolution of 2**-31 is far below anything a collision resolves.
      call rng_next(s, x)
      a = real(shiftr(x, 32), dp) * two_m31 - 1.0_dp
      b = real(iand(x, mask32), dp) * two_m31 - 1.0_dp
      q = a * a + b * b
      e(1, j) = a
      e(2, j) = b
      e(3, j) = q
      j = j + merge(1, 0, q < 1.0_dp .and. q > 0.0_dp)
    end do
    do j = 1, m
      q = e(3, j)
      root = 2.0_dp * sqrt(1.0_dp - q)
      e(1, j) = e(1, j) * root
      e(2, j) = e(2, j) * root
      e(3, j) = 1.0_dp - 2.0_dp * q
    end do
  end subroutine rng_unit_vectors

  !> Advance the state by 2**128 draws.
  pure subroutine rng_jump(s)
    integer(i8), intent(inout) :: s(4)
    integer(i8) :: acc(4), dummy
    integer :: k, b
    acc = 0_i8
    do k = 1, 4
      do b = 0, 63
        if (btest(jump_poly(k), b)) acc = ieor(acc, s)
        call rng_next(s, dummy)
      end do
    end do
    s = acc
  end subroutine rng_jump

end module granf_rng
