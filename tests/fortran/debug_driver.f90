!> The kernel under its debug build (tests/test_kernel_debug_build.py):
!> every boundary routine and every flow, small and short, with gfortran's
!> run-time checks on (bounds, shapes, aliasing of array sections, ...).
!> Prints "ok" and stops normally, or reports the first failure and exits 1.
program debug_driver
  use granf_kinds, only: dp, i4, i8
  use granf_api, only: seed_streams, uniform_draws, unit_vector_draws, maxwellian_init, scatter_draws, &
                       collide_pairs, dsmc_advance, kernel_codes
  implicit none
  integer(i4), parameter :: n1 = 40, n2 = 24, ntot = n1 + n2, nrep = 3, nsteps = 30, every = 5
  integer(i8) :: state(4, nrep), tallies(14, nrep)
  real(dp) :: v(3, ntot, nrep), replica(7, nrep), moments(6, 2, nsteps / every, nrep)
  real(dp) :: energy(2, nsteps / every, nrep), u(7), e(3, 5), h(3, 4), vk(3, 3), vl(3, 3), dk(3), dl(3)
  real(dp) :: p_before(3), p_after(3)
  integer(i4) :: ierr, flow, r, codes(5), positions(5)

  call kernel_codes(codes, positions)
  call check(all(codes == [0, 1, 2, 3, 4]) .and. all(positions == [1, 2, 3, 4, 5]), "kernel_codes")
  call seed_streams(7_i8, nrep, state)
  call uniform_draws(state(:, 1), 7, u)
  call check(all(u >= 0.0_dp .and. u < 1.0_dp), "uniform_draws")
  call unit_vector_draws(state(:, 1), 5, e)
  call check(all(abs(sum(e * e, dim=1) - 1.0_dp) < 1e-12_dp), "unit_vector_draws")
  call scatter_draws(state(:, 1), [1.0_dp, 0.5_dp, -0.2_dp], 4, h)
  vk = 1.0_dp
  vl = -1.0_dp
  call collide_pairs(state(:, 1), 3, vk, vl, 0.3_dp, 0.7_dp, 0.8_dp, dk, dl)
  call check(all(dk + dl <= 1e-12_dp), "collide_pairs loses energy")
  call maxwellian_init(state(:, 1), 4, -1.0_dp, 1.0_dp, vk, ierr)
  call check(ierr == 2, "maxwellian_init names a bad mass")

  do flow = 0, 2
    do r = 1, nrep
      call maxwellian_init(state(:, r), n1, 0.3_dp, 1.0_dp, v(:, 1:n1, r), ierr)
      call check(ierr == 0, "maxwellian_init")
      call maxwellian_init(state(:, r), n2, 0.7_dp, 1.0_dp, v(:, n1 + 1:ntot, r), ierr)
    end do
    p_before = 0.3_dp * sum(v(:, 1:n1, 1), dim=2) + 0.7_dp * sum(v(:, n1 + 1:ntot, 1), dim=2)
    replica(1:3, :) = 5.0_dp          ! the pair bounds on |g|
    replica(4:7, :) = 0.0_dp          ! the carries, the thermostat's energy
    call dsmc_advance([n1, n2, nsteps, every, flow, 3, 2], [0.3_dp, 0.7_dp, 0.7_dp, 0.8_dp, 0.9_dp, 0.5_dp, 0.6_dp, &
                      0.7_dp, merge(1.0_dp, 0.0_dp, flow == 1), 0.05_dp], v, state, replica, moments, energy, tallies, &
                      ierr)
    call check(ierr == 0, "dsmc_advance")
    call check(all(abs(v) < huge(1.0_dp)) .and. all(moments(1:3, :, :, :) > 0.0_dp), "finite state, positive T")
    ! one species may gain energy from the other; the mixture loses it
    call check(all(tallies(2:9:3, :) > 0_i8) .and. all(n1 * energy(1, :, :) + n2 * energy(2, :, :) <= 1e-12_dp), &
               "collisions, energy lost")
    if (flow /= 1) then   ! shear exchanges x-momentum with the walls' frame; the others conserve it
      p_after = 0.3_dp * sum(v(:, 1:n1, 1), dim=2) + 0.7_dp * sum(v(:, n1 + 1:ntot, 1), dim=2)
      call check(all(abs(p_after - p_before) < 1e-9_dp), "momentum conserved")
    end if
  end do
  print '(a)', "ok"

contains

  subroutine check(cond, what)
    logical, intent(in) :: cond
    character(*), intent(in) :: what
    if (.not. cond) then
      print '(2a)', "FAILED: ", what
      error stop 1
    end if
  end subroutine check

end program debug_driver
