!> The f2py boundary: plain explicit-shape arrays and integer error codes.
!>
!> Nothing here holds state; every generator state and particle array is
!> owned by the Python caller. Error codes (ierr): 0 ok, 1 bad size,
!> 2 bad mass, 3 bad temperature, 4 bad parameter.
module granf_api
  use granf_kinds, only: dp, i4, i8
  use granf_rng, only: rng_seed, rng_uniform, rng_unit_vector
  use granf_maxwell, only: maxwellian_velocities
  implicit none
  private
  public :: seed_streams, uniform_draws, unit_vector_draws, maxwellian_init

contains

  !> States of streams 0 .. nrep-1 for `seed`.
  subroutine seed_streams(seed, nrep, state)
    integer(i8), intent(in) :: seed
    integer(i4), intent(in) :: nrep
    integer(i8), intent(out) :: state(4, nrep)
    integer(i8) :: r
    do r = 1, nrep
      call rng_seed(seed, r - 1_i8, state(:, r))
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
    integer :: k
    do k = 1, n
      call rng_unit_vector(state, e(:, k))
    end do
  end subroutine unit_vector_draws

  subroutine maxwellian_init(state, n, mass, temperature, v, ierr)
    integer(i8), intent(inout) :: state(4)
    integer(i4), intent(in) :: n
    real(dp), intent(in) :: mass, temperature
    real(dp), intent(out) :: v(3, n)
    integer(i4), intent(out) :: ierr
    ierr = 0
    if (n < 1) then
      ierr = 1
    else if (.not. (mass > 0.0_dp .and. mass < huge(mass))) then
      ierr = 2
    else if (.not. (temperature > 0.0_dp .and. temperature < huge(temperature))) then
      ierr = 3
    end if
    if (ierr /= 0) then
      v = 0.0_dp
      return
    end if
    call maxwellian_velocities(state, mass, temperature, v)
  end subroutine maxwellian_init

end module granf_api
