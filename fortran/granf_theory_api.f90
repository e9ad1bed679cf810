!> The f2py boundary of the theory's compiled paths: plain explicit-shape
!> arrays, no state. Long calls release the GIL (f2py threadsafe): they touch
!> no Python object.
module granf_theory_api
  use granf_kinds, only: dp, i4
  use granf_gaussian_pairs, only: gp_pair => pair_integrals, gp_residuals => scale_mixture_residuals, &
                                  gp_jacobian => scale_mixture_jacobian
  implicit none
  private
  public :: pair_integrals, scale_mixture_residuals, scale_mixture_jacobian

contains

  !> I[h] (h = xx, yy, zz, xy, V4) for npair pairs of covariances s1(:, n),
  !> s2(:, n) (entries xx, yy, zz, xy) and k(n), on the u-rule (t, wt) of
  !> granf.theory.gaussian_pairs.
  subroutine pair_integrals(npair, nodes, s1, s2, k, t, wt, out)
    !f2py threadsafe
    integer(i4), intent(in) :: npair, nodes
    real(dp), intent(in) :: s1(4, npair), s2(4, npair), k(npair), t(nodes), wt(nodes)
    real(dp), intent(out) :: out(5, npair)
    integer :: n
    do n = 1, npair
      call gp_pair(s1(:, n), s2(:, n), k(n), t, wt, out(:, n))
    end do
  end subroutine pair_integrals

  !> The scale-mixture closure's residuals R(:, n) at npt points z(:, n)
  !> (scale_mixture.residuals), theta(:, n) from log gamma = z(10, n);
  !> k(:, :, n), or k(:, :, 1) at every point when nk = 1 (one mixture; the
  !> caller checks that nk is 1 or npt).
  subroutine scale_mixture_residuals(npt, nk, nodes, z, theta, k, factor, t, wt, R)
    !f2py threadsafe
    integer(i4), intent(in) :: npt, nk, nodes
    real(dp), intent(in) :: z(10, npt), theta(2, npt), k(2, 2, nk), factor(2, 2)
    real(dp), intent(in) :: t(nodes), wt(nodes)
    real(dp), intent(out) :: R(10, npt)
    integer :: n
    do n = 1, npt
      call gp_residuals(z(:, n), theta(:, n), k(:, :, merge(n, 1, nk > 1)), factor, t, wt, R(:, n))
    end do
  end subroutine scale_mixture_residuals

  !> R(:, n) and the exact Jacobian J(:, :, n) of the scale-mixture closure at
  !> npt points z(:, n) (scale_mixture.residuals_and_jacobian), every a2 >= 0:
  !> theta(:, 1, n) = theta_i and theta(:, 2, n) = d theta_i / d log gamma,
  !> k as in scale_mixture_residuals, rule(:, 1) = t and rule(:, 2) = wt.
  subroutine scale_mixture_jacobian(npt, nk, nodes, z, theta, k, factor, rule, R, J)
    !f2py threadsafe
    integer(i4), intent(in) :: npt, nk, nodes
    real(dp), intent(in) :: z(10, npt), theta(2, 2, npt), k(2, 2, nk), factor(2, 2), rule(nodes, 2)
    real(dp), intent(out) :: R(10, npt), J(10, 10, npt)
    integer :: n
    do n = 1, npt
      call gp_jacobian(z(:, n), theta(:, 1, n), theta(:, 2, n), k(:, :, merge(n, 1, nk > 1)), factor, &
                       rule(:, 1), rule(:, 2), R(:, n), J(:, :, n))
    end do
  end subroutine scale_mixture_jacobian

end module granf_theory_api
