!> Named codes the kernel shares with its Python driver: the error codes of
!> the f2py boundary and the positions of the `effects` counters.
!> granf.dsmc.state mirrors them; kernel_codes (granf_api) hands them to
!> Python, and tests/test_dsmc_kernel.py checks that the two agree.
module granf_codes
  implicit none
  private
  public :: ierr_ok, ierr_size, ierr_mass, ierr_temperature, ierr_parameter, n_errors
  public :: effect_shear_updates, effect_thermostat_rescales, effect_temperature, effect_tensor, &
            effect_energy, n_effects

  !> ierr of the boundary routines: a bad particle count, mass, temperature, other parameter.
  integer, parameter :: ierr_ok = 0, ierr_size = 1, ierr_mass = 2, ierr_temperature = 3, ierr_parameter = 4
  integer, parameter :: n_errors = 5
  !> What was done, counted per replica: particle updates by the shear stage,
  !> particle rescales by the thermostat, particle-sample accumulations of
  !> the temperatures and of the full tensor, collisional-energy updates.
  integer, parameter :: effect_shear_updates = 1, effect_thermostat_rescales = 2, effect_temperature = 3, &
                        effect_tensor = 4, effect_energy = 5
  integer, parameter :: n_effects = 5
end module granf_codes
