!> The f2py boundary: plain explicit-shape arrays and integer error codes.
!>
!> Nothing here holds state; every generator state and particle array is
!> owned by the Python caller. Error codes (ierr) are granf_codes' ierr_*.
module granf_api
  use granf_kinds, only: dp, i4, i8
  use granf_codes, only: ierr_ok, ierr_size, ierr_mass, ierr_temperature, ierr_parameter, &
                         effect_shear_updates, effect_thermostat_rescales, effect_temperature, effect_tensor, &
                         effect_energy, n_effects
  use granf_rng, only: rng_seed, rng_jump, rng_uniform, rng_unit_vectors, rng_next
  use granf_maxwell, only: maxwellian_velocities
  use granf_collide, only: scatter_impulse, binary_collision, candidate_pair
  use granf_dsmc, only: advance_replica, flow_free, flow_cooling
  implicit none
  private
  public :: seed_streams, uniform_draws, unit_vector_draws, maxwellian_init, scatter_draws, collide_pairs, &
            candidate_draws, dsmc_advance, max_threads, kernel_codes

contains

  !> States of streams 0 .. nrep-1 for `seed`: stream r is stream r-1
  !> advanced by one jump, so seeding R streams costs R jumps, not R^2/2.
  subroutine seed_streams(seed, nrep, state)
    integer(i8), intent(in) :: seed
    integer(i4), intent(in) :: nrep
    integer(i8), intent(out) :: state(4, nrep)
    integer :: r
    if (nrep < 1) return
    call rng_seed(seed, 0_i8, state(:, 1))
    do r = 2, nrep
      state(:, r) = state(:, r - 1)
      call rng_jump(state(:, r))
    end do
  end subroutine seed_streams

  subroutine uniform_draws(state, n, u)
    integer(i8), intent(inout) :: state(4)
    integer(i4), intent(in) :: n
    real(dp), intent(out) :: u(n)
    integer :: k
    do k = 1, n
      call rng_uniform(state, u(k))
    end do
  end subroutine uniform_draws

  subroutine unit_vector_draws(state, n, e)
    integer(i8), intent(inout) :: state(4)
    integer(i4), intent(in) :: n
    real(dp), intent(out) :: e(3, n)
    call rng_unit_vectors(state, e)
  end subroutine unit_vector_draws

  subroutine maxwellian_init(state, n, mass, temperature, v, ierr)
    integer(i8), intent(inout) :: state(4)
    integer(i4), intent(in) :: n
    real(dp), intent(in) :: mass, temperature
    real(dp), intent(out) :: v(3, n)
    integer(i4), intent(out) :: ierr
    ierr = ierr_ok
    if (n < 1) then
      ierr = ierr_size
    else if (.not. (mass > 0.0_dp .and. mass < huge(mass))) then
      ierr = ierr_mass
    else if (.not. (temperature > 0.0_dp .and. temperature < huge(temperature))) then
      ierr = ierr_temperature
    end if
    if (ierr /= ierr_ok) then
      v = 0.0_dp
      return
    end if
    call maxwellian_velocities(state, mass, temperature, v)
  end subroutine maxwellian_init

  !> n impulses (g.s) s of accepted collisions for one relative velocity g,
  !> as the collision stage draws them.
  subroutine scatter_draws(state, g, n, h)
    integer(i8), intent(inout) :: state(4)
    real(dp), intent(in) :: g(3)
    integer(i4), intent(in) :: n
    real(dp), intent(out) :: h(3, n)
    integer :: k
    do k = 1, n
      call scatter_impulse(state, g, h(:, k))
    end do
  end subroutine scatter_draws

  !> Collide n pairs (vk(:, c), vl(:, c)) once each with the kernel's rule.
  subroutine collide_pairs(state, n, vk, vl, mass_k, mass_l, restitution, de_k, de_l)
    integer(i8), intent(inout) :: state(4)
    integer(i4), intent(in) :: n
    real(dp), intent(inout) :: vk(3, n), vl(3, n)
    real(dp), intent(in) :: mass_k, mass_l, restitution
    real(dp), intent(out) :: de_k(n), de_l(n)
    integer :: c
    do c = 1, n
      call binary_collision(state, vk(:, c), vl(:, c), mass_k, mass_l, restitution, de_k(c), de_l(c))
    end do
  end subroutine collide_pairs

  !> n candidate pairs drawn as a pair's collision stage draws them (the
  !> tests check their distribution): picks(:, c) = (k, l).
  subroutine candidate_draws(state, first_i, n_i, first_j, n_j, same_species, n, picks)
    integer(i8), intent(inout) :: state(4)
    integer(i4), intent(in) :: first_i, n_i, first_j, n_j, same_species, n
    integer(i4), intent(out) :: picks(2, n)
    integer(i8) :: bits
    integer :: c, k, l
    do c = 1, n
      call rng_next(state, bits)
      call candidate_pair(bits, first_i, n_i, first_j, n_j, same_species /= 0, k, l)
      picks(:, c) = [k, l]
    end do
  end subroutine candidate_draws

  !> The named codes, for the Python mirror's test: the error codes in the
  !> order ok, size, mass, temperature, parameter, and the positions of
  !> shear updates, thermostat rescales, temperature, tensor and energy
  !> accumulations in `effects`.
  subroutine kernel_codes(error_codes, effect_positions)
    ! f2py reads this file alone, so the shapes at the boundary are literals
    ! (granf_codes' n_errors and n_effects; checked in dsmc_advance).
    integer(i4), intent(out) :: error_codes(5), effect_positions(5)
    error_codes = [ierr_ok, ierr_size, ierr_mass, ierr_temperature, ierr_parameter]
    effect_positions = [effect_shear_updates, effect_thermostat_rescales, effect_temperature, effect_tensor, &
                        effect_energy]
  end subroutine kernel_codes

  !> Threads OpenMP would use (1 when built without OpenMP).
  subroutine max_threads(n)
    integer(i4), intent(out) :: n
    n = 1
    !$ block
    !$   use omp_lib, only: omp_get_max_threads
    !$   n = omp_get_max_threads()
    !$ end block
  end subroutine max_threads

  !> Advance every replica by nsteps steps (see granf_dsmc). Replicas run in
  !> parallel on `threads` threads; each owns its stream and its slices of the
  !> arrays, so results do not depend on the thread count. The call releases
  !> the GIL (f2py threadsafe): it touches no Python object, so other Python
  !> threads (a second run, a Dask worker's event loop) go on meanwhile.
  subroutine dsmc_advance(n1, n2, ntot, nrep, v, state, g_max, carry, thermostat, mass, restitution, rate, &
                          shear_rate, dt, nsteps, sample_every, flow, measure, nsamples, threads, &
                          moments, energy_change, counters, effects, ierr)
    !f2py threadsafe
    integer(i4), intent(in) :: n1, n2, ntot, nrep, nsteps, sample_every, flow, measure, nsamples, threads
    real(dp), intent(inout) :: v(3, ntot, nrep)
    integer(i8), intent(inout) :: state(4, nrep)
    real(dp), intent(inout) :: g_max(3, nrep), carry(3, nrep)
    real(dp), intent(inout) :: thermostat(nrep)       ! the cooling thermostat's energy (0: not yet set)
    real(dp), intent(in) :: mass(2), restitution(3), rate(3), shear_rate, dt
    real(dp), intent(out) :: moments(6, 2, nsamples, nrep)
    real(dp), intent(out) :: energy_change(2, nsamples, nrep)
    integer(i8), intent(out) :: counters(3, 3, nrep)
    integer(i8), intent(out) :: effects(5, nrep)      ! (n_effects, nrep): a literal for f2py
    integer(i4), intent(out) :: ierr
    integer :: r
    integer(i8) :: stream_own(4), counters_own(3, 3), effects_own(n_effects)
    real(dp) :: g_own(3), carry_own(3), target_own

    ierr = ierr_ok
    moments = 0.0_dp
    energy_change = 0.0_dp
    counters = 0_i8
    effects = 0_i8
    if (n1 < 2 .or. n2 < 2 .or. ntot /= n1 + n2 .or. nrep < 1 .or. size(effects, 1) /= n_effects) then
      ierr = ierr_size
    else if (any(.not. (mass > 0.0_dp))) then
      ierr = ierr_mass
    else if (.not. (dt > 0.0_dp) .or. nsteps < 0 .or. sample_every < 1 .or. &
             nsamples /= nsteps / sample_every .or. flow < flow_free .or. flow > flow_cooling .or. &
             measure < 0 .or. measure > 3 .or. &
             any(.not. (restitution > 0.0_dp .and. restitution <= 1.0_dp)) .or. any(rate < 0.0_dp)) then
      ierr = ierr_parameter
    end if
    if (ierr /= ierr_ok) return

    ! Each replica's generator state, bounds, carries and counters are copied
    ! to the thread's own variables for the call: in the shared arrays the
    ! columns of neighbouring replicas share cache lines, and every random
    ! draw writing to them would bounce the line between cores (measured:
    ! two threads slower than one).
    !$omp parallel do schedule(static, 1) num_threads(max(threads, 1)) default(none) &
    !$omp   shared(nrep, state, g_max, carry, thermostat, v, n1, n2, mass, restitution, rate, shear_rate, dt, nsteps, &
    !$omp          sample_every, flow, measure, moments, energy_change, counters, effects) &
    !$omp   private(r, stream_own, g_own, carry_own, target_own, counters_own, effects_own)
    do r = 1, nrep
      stream_own = state(:, r)
      g_own = g_max(:, r)
      carry_own = carry(:, r)
      target_own = thermostat(r)
      counters_own = 0_i8
      effects_own = 0_i8
      call advance_replica(stream_own, v(:, :, r), n1, n2, mass, restitution, rate, shear_rate, dt, &
                           nsteps, sample_every, flow, measure, g_own, carry_own, target_own, moments(:, :, :, r), &
                           energy_change(:, :, r), counters_own, effects_own)
      state(:, r) = stream_own
      g_max(:, r) = g_own
      carry(:, r) = carry_own
      thermostat(r) = target_own
      counters(:, :, r) = counters_own
      effects(:, r) = effects_own
    end do
    !$omp end parallel do
  end subroutine dsmc_advance

end module granf_api
