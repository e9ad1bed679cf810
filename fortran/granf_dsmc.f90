!> One replica of the DSMC of Sec. IV, advanced by a number of time steps.
!>
!> Species 1 occupies v(:, 1:n1), species 2 v(:, n1+1:n1+n2). Pairs are
!> numbered 1 = (1,1), 2 = (2,2), 3 = (1,2). Flows: 0 free cooling,
!> 1 simple shear, 2 homogeneous cooling rescaled to constant temperature.
!>
!> Streaming and collisions are split symmetrically (stream dt/2, collide,
!> stream dt/2). The collision stage itself, candidates drawn at the start
!> of the step with the bound of that moment, is first order in dt, and so
!> are the samples: the time-step bias of the measured observables is
!> linear in dt (granf.accuracy.model.TIME_STEP_BIAS, measured by granf cost).
!>
!> The shear stream V_x -> V_x - a dt V_y is linear and the same for every
!> particle, so it is not applied step by step: between anchors the stored
!> velocities are u with V = (u_x - e u_y, u_y, u_z), e the shear strain
!> accumulated since the last anchor, and the collision stage works through
!> that map (granf_collide). The strain is applied to every particle only
!> where the velocities are looked at, at samples and at the end of the call:
!> one O(N) pass per sample instead of one per step.
module granf_dsmc
  use granf_kinds, only: dp, i8
  use granf_codes, only: effect_shear_updates, effect_thermostat_rescales, effect_temperature, effect_tensor, &
                         effect_energy, n_effects
  use granf_collide, only: collide_pair, pair_t, tally_t
  use granf_stream, only: shear_stream, rescale_peculiar
  use granf_measure, only: second_moments, trace_moments, kinetic_energy
  implicit none
  private
  public :: advance_replica, call_t, replica_t, flow_free, flow_shear, flow_cooling, measure_tensor, measure_energy

  integer, parameter :: flow_free = 0, flow_shear = 1, flow_cooling = 2
  !> Bits of `measure`: the full pressure tensor (else the temperatures only),
  !> and the collisional energy (for the cooling rates).
  integer, parameter :: measure_tensor = 1, measure_energy = 2

  !> What one call does to every replica: the species' sizes, the steps and
  !> their sampling, the flow, what is measured, and the physics (masses,
  !> restitution and collision-rate factors per pair (1,1), (2,2), (1,2),
  !> the shear rate and the time step).
  type :: call_t
    integer :: n1 = 0, n2 = 0, nsteps = 0, sample_every = 1, flow = flow_free, measure = 0
    real(dp) :: mass(2) = 0.0_dp, restitution(3) = 1.0_dp, rate(3) = 0.0_dp, shear_rate = 0.0_dp, dt = 0.0_dp
  end type call_t

  !> What a replica carries from one call to the next besides its velocities:
  !> its generator state (xoshiro256**), the pair bounds on |g| and the
  !> carried fractions of a candidate, the cooling thermostat's energy (0
  !> until the first call takes the current one: kept by the caller, so a
  !> trajectory does not depend on how its steps are split into calls), and
  !> its counters (candidates, collisions, bound exceeded) x pair and effects
  !> (positions: granf_codes' effect_*).
  type :: replica_t
    integer(i8) :: stream(4) = 0_i8
    real(dp) :: g_max(3) = 0.0_dp, carry(3) = 0.0_dp, energy_target = 0.0_dp
    integer(i8) :: counters(3, 3) = 0_i8, effects(n_effects) = 0_i8
  end type replica_t

contains

  !> Advance `run%nsteps` steps of length dt; every `run%sample_every` steps
  !> store the species' second moments and the energy each species gained in
  !> collisions since the previous sample (per particle).
  pure subroutine advance_replica(run, rep, v, moments, energy_change)
    type(call_t), intent(in) :: run
    type(replica_t), intent(inout) :: rep
    real(dp), intent(inout), contiguous :: v(:, :)
    real(dp), intent(out) :: moments(:, :, :)        ! (6, 2, nsamples)
    real(dp), intent(out) :: energy_change(:, :)     ! (2, nsamples)
    integer :: step, sample, f1, f2, n, p
    real(dp) :: de(2), de_step(2), e_species(2), strain
    logical :: tensor, account
    type(pair_t) :: pairs(3)       ! (1,1), (2,2), (1,2)
    type(tally_t) :: tally(3)

    associate (n1 => run%n1, n2 => run%n2, nsteps => run%nsteps, sample_every => run%sample_every, &
               flow => run%flow, measure => run%measure, mass => run%mass, restitution => run%restitution, &
               rate => run%rate, shear_rate => run%shear_rate, dt => run%dt, stream => rep%stream, &
               g_max => rep%g_max, carry => rep%carry, energy_target => rep%energy_target, &
               counters => rep%counters, effects => rep%effects)
    tensor = iand(measure, measure_tensor) /= 0
    account = iand(measure, measure_energy) /= 0
    n = n1 + n2

    f1 = 1
    f2 = n1 + 1
    pairs(1) = pair_t(f1, n1, f1, n1, .true., mass(1), mass(1), restitution(1), rate(1))
    pairs(2) = pair_t(f2, n2, f2, n2, .true., mass(2), mass(2), restitution(2), rate(2))
    pairs(3) = pair_t(f1, n1, f2, n2, .false., mass(1), mass(2), restitution(3), rate(3))
    do p = 1, 3
      tally(p)%candidates = counters(1, p)
      tally(p)%collisions = counters(2, p)
      tally(p)%exceeded = counters(3, p)
    end do
    de = 0.0_dp
    sample = 0
    if (flow == flow_cooling .and. .not. (energy_target > 0.0_dp)) then
      energy_target = kinetic_energy(v(:, 1:n1), mass(1)) + kinetic_energy(v(:, f2:n1 + n2), mass(2))
    end if
    strain = 0.0_dp
    do step = 1, nsteps
      if (flow == flow_shear) strain = strain + 0.5_dp * shear_rate * dt   ! the leading half-stream
      do p = 1, 3
        tally(p)%de_i = 0.0_dp
        tally(p)%de_j = 0.0_dp
        call collide_pair(stream, v, pairs(p), dt, strain, g_max(p), carry(p), account, tally(p))
      end do
      ! The species' gains in the order they were always summed: (1,1) then (1,2), (2,2) then (1,2).
      de_step(1) = tally(1)%de_i + tally(3)%de_i
      de_step(2) = tally(2)%de_i + tally(3)%de_j
      de = de + de_step
      if (flow == flow_cooling) then
        call rescale_peculiar(v, n1, mass, energy_target, e_species)
        effects(effect_thermostat_rescales) = effects(effect_thermostat_rescales) + n
      end if
      if (flow == flow_shear) strain = strain + 0.5_dp * shear_rate * dt  ! the trailing half-stream
      if (mod(step, sample_every) == 0) then
        ! A sample is an anchor too: the moments' pass applies the strain.
        sample = sample + 1
        if (tensor) then
          call second_moments(v(:, 1:n1), strain, mass(1), moments(:, 1, sample))
          call second_moments(v(:, f2:n1 + n2), strain, mass(2), moments(:, 2, sample))
          effects(effect_tensor) = effects(effect_tensor) + n
        else if (flow == flow_cooling) then
          ! the thermostat has just summed the species' energies: m <V.V>/3 = (2/3) e_i / N_i
          moments(1:3, 1, sample) = 2.0_dp * e_species(1) / (3.0_dp * n1)
          moments(1:3, 2, sample) = 2.0_dp * e_species(2) / (3.0_dp * n2)
          moments(4:6, :, sample) = 0.0_dp
        else
          call trace_moments(v(:, 1:n1), strain, mass(1), moments(:, 1, sample))
          call trace_moments(v(:, f2:n1 + n2), strain, mass(2), moments(:, 2, sample))
        end if
        if (flow == flow_shear) then
          effects(effect_shear_updates) = effects(effect_shear_updates) + n
          strain = 0.0_dp
        end if
        effects(effect_temperature) = effects(effect_temperature) + n
        energy_change(1, sample) = de(1) / real(n1, dp)
        energy_change(2, sample) = de(2) / real(n2, dp)
        de = 0.0_dp
      else if (step == nsteps .and. flow == flow_shear) then    ! the end of the call: V itself again
        call shear_stream(v, strain)
        effects(effect_shear_updates) = effects(effect_shear_updates) + n
        strain = 0.0_dp
      end if
    end do
    do p = 1, 3
      counters(:, p) = [tally(p)%candidates, tally(p)%collisions, tally(p)%exceeded]
    end do
    effects(effect_energy) = effects(effect_energy) + sum(tally%accounted)
    end associate
  end subroutine advance_replica

end module granf_dsmc
