!> The f2py boundary: plain arrays (explicit or, where a routine takes whole
!> groups, assumed shape, checked here) and integer error codes.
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
  use granf_dsmc, only: advance_replica, call_t, replica_t, flow_free, flow_cooling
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
  !> Advance every replica by sizes(3) steps (granf_dsmc's advance_replica),
  !> the replicas spread over sizes(7) OpenMP threads, the GIL released.
  !> The arrays' last dimension is the replica; sizes, physics, replica and
  !> tallies are groups of what granf_dsmc's call_t and replica_t hold:
  !>   sizes   = n1, n2, nsteps, sample_every, flow, measure, threads
  !>   physics = mass(2), restitution(3), rate(3), shear_rate, dt
  !>   replica = g_max(3), carry(3), the cooling thermostat's energy (0: not yet set)
  !>   tallies = counters (3, 3) in column order, then effects (n_effects), written
  !> moments (6, 2, S, R) and energy_change (2, S, R) are written, S = nsteps / sample_every.
  subroutine dsmc_advance(sizes, physics, v, stream, replica, moments, energy_change, tallies, ierr)
    !f2py threadsafe
    ! Kinds as intrinsic expressions (= granf_kinds' i4, dp, i8): f2py's wrapper
    ! of an assumed-shape routine sees this routine alone, not granf_kinds.
    integer(selected_int_kind(9)), intent(in) :: sizes(7)
    real(kind(1.0d0)), intent(in) :: physics(10)
    real(kind(1.0d0)), intent(inout), contiguous :: v(:, :, :)
    integer(selected_int_kind(18)), intent(inout) :: stream(:, :)
    real(kind(1.0d0)), intent(inout) :: replica(:, :)
    real(kind(1.0d0)), intent(inout) :: moments(:, :, :, :)
    real(kind(1.0d0)), intent(inout) :: energy_change(:, :, :)
    integer(selected_int_kind(18)), intent(inout) :: tallies(:, :)
    integer(selected_int_kind(9)), intent(out) :: ierr
    integer :: r, nrep, nsamples, threads
    type(call_t) :: run
    type(replica_t) :: own

    ierr = ierr_ok
    run = call_t(sizes(1), sizes(2), sizes(3), sizes(4), sizes(5), sizes(6), physics(1:2), physics(3:5), &
                 physics(6:8), physics(9), physics(10))
    threads = sizes(7)
    nrep = size(v, 3)
    nsamples = size(moments, 3)
    if (run%n1 < 2 .or. run%n2 < 2 .or. size(v, 1) /= 3 .or. size(v, 2) /= run%n1 + run%n2 .or. nrep < 1 .or. &
        any(shape(stream) /= [4, nrep]) .or. any(shape(replica) /= [7, nrep]) .or. &
        any(shape(moments) /= [6, 2, nsamples, nrep]) .or. any(shape(energy_change) /= [2, nsamples, nrep]) .or. &
        any(shape(tallies) /= [9 + n_effects, nrep])) then
      ierr = ierr_size
    else if (any(.not. (run%mass > 0.0_dp))) then
      ierr = ierr_mass
    else if (.not. (run%dt > 0.0_dp) .or. run%nsteps < 0 .or. run%sample_every < 1 .or. &
             nsamples /= run%nsteps / run%sample_every .or. run%flow < flow_free .or. run%flow > flow_cooling .or. &
             run%measure < 0 .or. run%measure > 3 .or. &
             any(.not. (run%restitution > 0.0_dp .and. run%restitution <= 1.0_dp)) .or. any(run%rate < 0.0_dp)) then
      ierr = ierr_parameter
    end if
    if (ierr /= ierr_ok) return
    moments = 0.0_dp
    energy_change = 0.0_dp
    tallies = 0_i8

    ! Each replica's generator state, bounds, carries and counters are copied
    ! to the thread's own replica_t for the call: in the shared arrays the
    ! columns of neighbouring replicas share cache lines, and every random
    ! draw writing to them would bounce the line between cores (measured:
    ! two threads slower than one).
    !$omp parallel do schedule(static, 1) num_threads(max(threads, 1)) default(none) &
    !$omp   shared(nrep, run, stream, replica, v, moments, energy_change, tallies) private(r, own)
    do r = 1, nrep
      own = replica_t(stream(:, r), replica(1:3, r), replica(4:6, r), replica(7, r), 0_i8, 0_i8)
      call advance_replica(run, own, v(:, :, r), moments(:, :, :, r), energy_change(:, :, r))
      stream(:, r) = own%stream
      replica(1:3, r) = own%g_max
      replica(4:6, r) = own%carry
      replica(7, r) = own%energy_target
      tallies(1:9, r) = reshape(own%counters, [9])
      tallies(10:, r) = own%effects
    end do
    !$omp end parallel do
  end subroutine dsmc_advance

end module granf_api
