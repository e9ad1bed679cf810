!> The collision stage of Sec. IV for one species pair.
!>
!> Candidates are accepted with probability |g|/g_max (g_max: the pair's own
!> bound on the relative speed), and the impulse of an accepted pair uses
!>     (g.s) s = (g - |g| n) / 2,   n uniform on the sphere,
!> which is (g.s) s for s drawn from the (g_hat.s)-weighted hemisphere: the
!> same kernel as the paper's "s uniform, accept with Theta(g.s)(g.s)/max"
!> rule (tested in tests/test_dsmc_kernel.py), with four times fewer rejections.
module granf_collide
  use granf_kinds, only: dp, i8
  use granf_rng, only: rng_next, rng_unit_vectors
  implicit none
  private
  public :: collide_pair, scatter_impulse, binary_collision, candidate_pair, pair_t, tally_t

  !> A species pair's collision stage: the particles v(:, first_i : first_i
  !> + n_i - 1) of species i against those of species j (the same range for a
  !> like pair), the masses, alpha_ij and rate = pi sigma_ij^2 n_j.
  type :: pair_t
    integer :: first_i, n_i, first_j, n_j
    logical :: same_species
    real(dp) :: mass_i, mass_j, restitution, rate
  end type pair_t

  !> What a pair's collision stage did: counts added up over the steps, and
  !> the energy each species gained (de_j stays 0 for a like pair).
  type :: tally_t
    integer(i8) :: candidates = 0_i8, collisions = 0_i8, exceeded = 0_i8
    integer(i8) :: accounted = 0_i8   ! particle updates whose energy was accumulated
    real(dp) :: de_i = 0.0_dp, de_j = 0.0_dp
  end type tally_t

contains

  !> The candidate pair (k, l) of one 64-bit draw: two 31-bit fractions
  !> scaled by multiply-shift (Lemire; bias below n / 2**31), k among the n_i
  !> particles from first_i, l among the n_j from first_j or, for a like
  !> pair, among the other n_i - 1 (never k itself).
  pure subroutine candidate_pair(bits, first_i, n_i, first_j, n_j, same_species, k, l)
    integer(i8), intent(in) :: bits
    integer, intent(in) :: first_i, n_i, first_j, n_j
    logical, intent(in) :: same_species
    integer, intent(out) :: k, l
    integer(i8), parameter :: mask31 = 2147483647_i8
    integer(i8) :: hi, lo
    hi = shiftr(bits, 33)
    lo = iand(shiftr(bits, 2), mask31)
    k = first_i + int(shiftr(hi * int(n_i, i8), 31))
    if (same_species) then
      l = first_i + int(shiftr(lo * int(n_i - 1, i8), 31))
      if (l >= k) l = l + 1
    else
      l = first_j + int(shiftr(lo * int(n_j, i8), 31))
    end if
  end subroutine candidate_pair

  !> (g.s) s = (g - |g| n) / 2 of an accepted collision with relative
  !> velocity g and the unit vector n; the collision stage's rule.
  pure function impulse(g, n) result(h)
    real(dp), intent(in) :: g(3), n(3)
    real(dp) :: h(3)
    h = 0.5_dp * (g - sqrt(g(1) * g(1) + g(2) * g(2) + g(3) * g(3)) * n)
  end function impulse

  !> (g.s) s for one accepted collision with relative velocity g.
  pure subroutine scatter_impulse(stream, g, h)
    integer(i8), intent(inout) :: stream(4)
    real(dp), intent(in) :: g(3)
    real(dp), intent(out) :: h(3)
    real(dp) :: e(3, 1)
    call rng_unit_vectors(stream, e)
    h = impulse(g, e(:, 1))
  end subroutine scatter_impulse

  !> The inelastic collision of an accepted pair, Eqs. (4.3)-(4.4):
  !> V_k -> V_k - mu_ji (1 + alpha)(g.s) s,  V_l -> V_l + mu_ij (1 + alpha)(g.s) s,
  !> with the energies each particle gained.
  pure subroutine binary_collision(stream, vk, vl, mass_k, mass_l, restitution, de_k, de_l)
    integer(i8), intent(inout) :: stream(4)
    real(dp), intent(inout) :: vk(3), vl(3)
    real(dp), intent(in) :: mass_k, mass_l, restitution
    real(dp), intent(out) :: de_k, de_l
    real(dp) :: h(3), impulse_scale
    call scatter_impulse(stream, vk - vl, h)
    impulse_scale = (1.0_dp + restitution) / (mass_k + mass_l)
    call energy_gains(vk, vl, h, mass_k, mass_l, impulse_scale, de_k, de_l)
    vk = vk - (impulse_scale * mass_l) * h
    vl = vl + (impulse_scale * mass_k) * h
  end subroutine binary_collision

  !> The energies particles k and l gain when V_k -> V_k - c m_l h and
  !> V_l -> V_l + c m_k h, c = impulse_scale = (1 + alpha)/(m_k + m_l)
  !> (V before the collision), from
  !> |V - c h|^2 - |V|^2 = c^2 h.h - 2 c V.h: no difference of two large
  !> energies is formed.
  pure subroutine energy_gains(vk, vl, h, mass_k, mass_l, impulse_scale, de_k, de_l)
    real(dp), intent(in) :: vk(3), vl(3), h(3), mass_k, mass_l, impulse_scale
    real(dp), intent(out) :: de_k, de_l
    real(dp) :: hh
    hh = h(1) * h(1) + h(2) * h(2) + h(3) * h(3)
    de_k = 0.5_dp * mass_k * (impulse_scale * mass_l) &
           * ((impulse_scale * mass_l) * hh - 2.0_dp * (vk(1) * h(1) + vk(2) * h(2) + vk(3) * h(3)))
    de_l = 0.5_dp * mass_l * (impulse_scale * mass_k) &
           * ((impulse_scale * mass_k) * hh + 2.0_dp * (vl(1) * h(1) + vl(2) * h(2) + vl(3) * h(3)))
  end subroutine energy_gains

  !> Collisions of the pair's particles during dt, counted in `tally`.
  !> A like pair (same_species) draws 0.5 n_i rate g_max dt candidates, an
  !> unlike pair n_i rate g_max dt (the paper's (i,j) and (j,i) stages merged,
  !> since N_i n_j = N_j n_i); `carry` keeps the fractional part between steps.
  !> Post-collision rules (4.3)-(4.4).
  !> strain: the stored velocities are u with V = (u_x - strain u_y, u_y, u_z)
  !> (the shear stream not yet applied, see granf_dsmc); a collision changes
  !> V by dV, so u by (dV_x + strain dV_y, dV_y, dV_z). Zero outside shear,
  !> where every operation below reduces exactly to the plain rule.
  pure subroutine collide_pair(stream, v, pair, dt, strain, g_max, carry, account, tally)
    integer(i8), intent(inout) :: stream(4)   ! the replica's generator state
    real(dp), intent(inout), contiguous :: v(:, :)
    type(pair_t), intent(in) :: pair
    real(dp), intent(in) :: dt, strain
    real(dp), intent(inout) :: g_max, carry   ! the pair's bound on |g|, the fractional candidate
    logical, intent(in) :: account            ! accumulate the collisional energy (only for zeta)
    type(tally_t), intent(inout) :: tally
    ! Candidates are drawn and gathered `batch` at a time (pass 1 below);
    ! the unit vectors of the impulses `unit_batch` at a time, as needed
    ! (those left over at the end of a call are not used). The trajectory is
    ! that of deciding the candidates one at a time from the same draws.
    integer, parameter :: batch = 64, unit_batch = 32
    real(dp) :: units(3, unit_batch)
    integer :: next_unit
    real(dp) :: expected, g(3), g2, vk(3), vl(3), dek, del, h(3), impulse_scale, bound2, ub(batch), g2b(batch), sum_i, sum_j
    integer(i8) :: st(4)
    logical :: energy, changed
    integer(i8) :: c0, count, bits, done, exceeded
    ! The pair's data in locals: the loop below reads them on every candidate.
    integer :: first_i, n_i, first_j, n_j
    logical :: same_species
    real(dp) :: mass_i, mass_j, restitution, rate
    integer(i8), parameter :: mask32 = 4294967295_i8
    real(dp), parameter :: two_m32 = 1.0_dp / 4294967296.0_dp
    integer :: k, l, b, nb, pick(2, batch)

    first_i = pair%first_i
    n_i = pair%n_i
    first_j = pair%first_j
    n_j = pair%n_j
    same_species = pair%same_species
    mass_i = pair%mass_i
    mass_j = pair%mass_j
    restitution = pair%restitution
    rate = pair%rate
    if (same_species) then
      if (n_i < 2) return
      expected = 0.5_dp * n_i * rate * g_max * dt + carry
    else
      if (n_i < 1 .or. n_j < 1) return
      expected = real(n_i, dp) * rate * g_max * dt + carry
    end if
    count = int(expected, i8)
    carry = expected - real(count, dp)
    tally%candidates = tally%candidates + count
    ! An elastic pair conserves energy exactly: no accounting to do.
    energy = account .and. restitution < 1.0_dp
    impulse_scale = (1.0_dp + restitution) / (mass_i + mass_j)
    ! The generator state and the squared bound in locals for the loop: the
    ! compiler keeps them in registers instead of in the caller's memory.
    st = stream
    bound2 = g_max * g_max
    ! The counts and the energy sums in locals too (a like pair's energy
    ! goes to de_i alone).
    done = 0
    exceeded = 0
    sum_i = 0.0_dp
    sum_j = 0.0_dp
    next_unit = unit_batch + 1

    do c0 = 0, count - 1, batch
      nb = int(min(int(batch, i8), count - c0))
      ! Pass 1: draw the batch's candidates, then gather their relative
      ! speeds in a loop of loads alone: the loads are independent of each
      ! other, so their cache misses overlap instead of each stalling the
      ! accept-reject branch of pass 2.
      do b = 1, nb
        call rng_next(st, bits)      ! one 64-bit draw picks both particles
        call candidate_pair(bits, first_i, n_i, first_j, n_j, same_species, k, l)
        pick(1, b) = k
        pick(2, b) = l
      end do
      ! The acceptance uniforms, two 32-bit fractions from each draw.
      do b = 1, nb, 2
        call rng_next(st, bits)
        ub(b) = real(shiftr(bits, 32), dp) * two_m32
        ub(b + 1) = real(iand(bits, mask32), dp) * two_m32
      end do
      do b = 1, nb
        g = v(:, pick(1, b)) - v(:, pick(2, b))
        g(1) = g(1) - strain * g(2)
        g2b(b) = g(1) * g(1) + g(2) * g(2) + g(3) * g(3)
      end do
      ! Pass 2: the candidates in order, as if drawn one at a time. Until the
      ! batch's first collision the gathered speeds are the current ones;
      ! after it a candidate may share a particle with a collided pair, so
      ! its speed is taken again (from cache).
      changed = .false.
      do b = 1, nb
        k = pick(1, b)
        l = pick(2, b)
        if (changed) then
          g = v(:, k) - v(:, l)
          g(1) = g(1) - strain * g(2)
          g2 = g(1) * g(1) + g(2) * g(2) + g(3) * g(3)
        else
          g2 = g2b(b)
        end if
        if (g2 > bound2) then
          exceeded = exceeded + 1
          g_max = sqrt(g2)      ! accepted with probability 1, bound raised
          bound2 = g_max * g_max
        else if (ub(b) * ub(b) * bound2 >= g2) then
          cycle                 ! rejected: probability 1 - |g|/g_max, no square root taken
        end if
        done = done + 1
        changed = .true.
        g = v(:, k) - v(:, l)
        g(1) = g(1) - strain * g(2)
        ! Rule (4.3)-(4.4) in V; the stored u change by the impulse mapped
        ! through the strain. One path with and without the energy accounting,
        ! so measuring never changes a trajectory.
        if (next_unit > unit_batch) then
          call rng_unit_vectors(st, units)
          next_unit = 1
        end if
        h = impulse(g, units(:, next_unit))
        next_unit = next_unit + 1
        if (energy) then
          vk = v(:, k)                            ! V before the collision
          vl = v(:, l)
          vk(1) = vk(1) - strain * vk(2)
          vl(1) = vl(1) - strain * vl(2)
          call energy_gains(vk, vl, h, mass_i, mass_j, impulse_scale, dek, del)
          sum_i = sum_i + dek
          if (same_species) then
            sum_i = sum_i + del
          else
            sum_j = sum_j + del
          end if
        end if
        h(1) = h(1) + strain * h(2)
        v(:, k) = v(:, k) - (impulse_scale * mass_j) * h
        v(:, l) = v(:, l) + (impulse_scale * mass_i) * h
      end do
    end do
    stream = st
    tally%collisions = tally%collisions + done
    tally%exceeded = tally%exceeded + exceeded
    tally%de_i = tally%de_i + sum_i
    if (.not. same_species) tally%de_j = tally%de_j + sum_j
    if (energy) tally%accounted = tally%accounted + 2 * done
  end subroutine collide_pair

end module granf_collide
