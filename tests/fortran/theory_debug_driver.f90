!> The theory's compiled paths under the debug build
!> (tests/test_kernel_debug_build.py): each boundary routine once, with
!> gfortran's run-time checks on. A Maxwellian pair at alpha = 1 has no
!> collisional moments (every I[h] vanishes); an anisotropic one has.
!> Prints "ok", or reports the first failure and exits 1.
program theory_debug_driver
  use granf_kinds, only: dp
  use granf_theory_api, only: pair_integrals, scale_mixture_residuals
  implicit none
  integer, parameter :: nodes = 6
  real(dp) :: t(nodes), wt(nodes), s(4, 2), out(5, 2), z(10, 2), theta(2, 2), k(2, 2, 1), R(10, 2)
  integer :: n
  do n = 1, nodes                     ! any positive rule will do here
    t(n) = (n / real(nodes + 1, dp))**2
    wt(n) = 0.1_dp * (1 + t(n))
  end do
  s(:, 1) = [0.5_dp, 0.5_dp, 0.5_dp, 0.0_dp]
  s(:, 2) = [0.7_dp, 0.4_dp, 0.4_dp, -0.1_dp]
  call pair_integrals(2, nodes, s(:, [1, 2]), s(:, [1, 2]), [1.0_dp, 1.0_dp], t, wt, out)
  call check(all(abs(out(:, 1)) < 1e-13_dp), "a Maxwellian pair at alpha = 1 has moments")
  call check(any(abs(out(:, 2)) > 1e-3_dp), "an anisotropic pair has none")
  z(:, 1) = [0.2_dp, -0.1_dp, -0.2_dp, 0.1_dp, -0.05_dp, -0.1_dp, 0.05_dp, 0.02_dp, 0.5_dp, 0.3_dp]
  z(:, 2) = z(:, 1)
  theta = 1.0_dp
  k(:, :, 1) = reshape([0.9_dp, 0.8_dp, 1.0_dp, 0.9_dp], [2, 2])
  call scale_mixture_residuals(2, 1, nodes, z, theta, k, reshape([0.3_dp, 0.2_dp, 0.2_dp, 0.3_dp], [2, 2]), &
                               t, wt, R)
  call check(maxval(abs(R(:, 1) - R(:, 2))) <= 0.0_dp .and. all(abs(R) < huge(1.0_dp)), "scale_mixture_residuals")
  print '(a)', "ok"

contains

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(*), intent(in) :: what
    if (.not. ok) then
      print '(2a)', "failed: ", what
      error stop 1
    end if
  end subroutine check

end program theory_debug_driver
