!> Exact collision integrals of two anisotropic Gaussians (Eqs. G1-G2 of
!> theory/gaussian_pairs.py) and the collisional moments of the
!> scale-mixture-a2 closure built from them: the compiled path of
!> granf/theory/gaussian_pairs.py's pair_integrals_of_components and
!> granf/theory/scale_mixture.py's _collisions, for real a2 >= 0 (where
!> a2 < 0 the two-point rule's nodes are complex and NumPy takes over).
!>
!> Covariances are given by their entries (xx, yy, zz, xy) (simple shear:
!> no xz, yz). Arithmetic is plain IEEE: a point outside the domain
!> (a2 >= 1, a negative covariance) gives NaN or Inf, as NumPy does, and the
!> solvers reject it there.
module granf_gaussian_pairs
  use granf_kinds, only: dp, pi
  use granf_pair_integrands, only: tilted_covariance, tilted_integrands, n_keys, n_entries
  implicit none
  private
  public :: pair_integrals, two_point_rule, scale_mixture_collisions, scale_mixture_residuals

contains

  !> I[h] for h = xx, yy, zz, xy, V4 (Eq. a3) of covariances s1 (particle 1)
  !> and s2, k = mu_ji (1 + alpha_ij). The u-integral of (G1) runs over
  !> phi = atan(u sqrt(2 tr(Sg)/3)) by the caller's rule: t = tan(phi)^2 at
  !> its nodes, wt = its weights times (1 + t) (dphi -> du).
  pure subroutine pair_integrals(s1, s2, k, t, wt, out)
    real(dp), intent(in) :: s1(4), s2(4), k, t(:), wt(:)
    real(dp), intent(out) :: out(n_keys)
    real(dp) :: c2, sg(4)
    real(dp), dimension(size(t)) :: u2, weight
    real(dp) :: L(size(t), n_entries + 1), h(size(t), n_keys)
    integer :: m
    sg = s1 + s2
    c2 = 1.5_dp / (sg(1) + sg(2) + sg(3))           ! 1 / (2 tr(Sg)/3)
    u2 = 2 * c2 * t                                 ! 2 u^2 at the nodes
    call tilted_covariance(size(t), s1, sg, u2, L)  ! Lambda_u (G2) and det(I + 2u^2 Sg), generated
    call tilted_integrands(size(t), L(:, 1:n_entries), k, h)
    weight = wt * sqrt(c2 / L(:, n_entries + 1))    ! du / sqrt(det P)
    do m = 1, n_keys
      out(m) = sum(weight * h(:, m)) * (2 / sqrt(pi))
    end do
  end subroutine pair_integrals

  !> The share w of the hot population and the shifts ea, eb of the two:
  !> the two-point Gauss rule of the inverse-gamma law with mean 1 and
  !> variance a2 >= 0 (scale_mixture.two_point_rule).
  elemental subroutine two_point_rule(a2, w, ea, eb)
    real(dp), intent(in) :: a2
    real(dp), intent(out) :: w, ea, eb
    real(dp) :: r, root
    r = 4 * a2 / (1 - a2)
    root = sqrt(r * r + 4 * a2)
    ea = (r + root) / 2
    eb = (r - root) / 2
    if (root > 0) then
      w = -eb / root
    else                    ! a2 = 0: one population, split in two halves
      w = 0.5_dp
    end if
  end subroutine two_point_rule

  !> coll_i (components xx, yy, zz, xy, V4) of the scale-mixture closure at
  !> one point: pi^-1/2 sum_j x_j s_ij^2 sum_pq w_p w_q I[h](S_ip, S_jq), with
  !> S_ip = (1 + e_p)(I + C_i)/(2 theta_i). c(:, i) = (C_xx, C_yy, C_xy) of
  !> species i, k(i, j) = mu_ji (1 + alpha_ij), factor(i, j) = x_j s_ij^2 / sqrt(pi).
  pure subroutine scale_mixture_collisions(theta, c, a2, k, factor, t, wt, coll)
    real(dp), intent(in) :: theta(2), c(3, 2), a2(2), k(2, 2), factor(2, 2), t(:), wt(:)
    real(dp), intent(out) :: coll(n_keys, 2)
    real(dp) :: share(2, 2), e(2, 2), s(4, 2, 2), base(4), I(n_keys)
    integer :: sp, p, j, q
    do sp = 1, 2
      call two_point_rule(a2(sp), share(1, sp), e(1, sp), e(2, sp))
      share(2, sp) = 1 - share(1, sp)
      base = [1 + c(1, sp), 1 + c(2, sp), 1 - c(1, sp) - c(2, sp), c(3, sp)] / (2 * theta(sp))
      do p = 1, 2
        s(:, p, sp) = (1 + e(p, sp)) * base
      end do
    end do
    coll = 0.0_dp
    do sp = 1, 2
      do p = 1, 2
        do j = 1, 2
          do q = 1, 2
            call pair_integrals(s(:, p, sp), s(:, q, j), k(sp, j), t, wt, I)
            coll(:, sp) = coll(:, sp) + (share(p, sp) * share(q, j) * factor(sp, j)) * I
          end do
        end do
      end do
    end do
  end subroutine scale_mixture_collisions

  !> R of the scale-mixture closure (scale_mixture.RESIDUALS) at one point
  !> z = (C_1 (xx, yy, xy), C_2, a2_1, a2_2, a*, log gamma), theta_i given:
  !> R_i,kl = 2 theta_i [a* (delta_kx M_i,yl + delta_lx M_i,yk) - coll_i,kl],
  !> R_i,4 = theta_i^2 [4 a* <V^2 V_x V_y>_i - coll_i,4] (Q1, Q2).
  pure subroutine scale_mixture_residuals(z, theta, k, factor, t, wt, R)
    real(dp), intent(in) :: z(10), theta(2), k(2, 2), factor(2, 2), t(:), wt(:)
    real(dp), intent(out) :: R(10)
    real(dp) :: coll(n_keys, 2), stream(n_keys), mxx, myy, mzz, mxy, th
    integer :: sp, o
    call scale_mixture_collisions(theta, reshape(z(1:6), [3, 2]), z(7:8), k, factor, t, wt, coll)
    do sp = 1, 2
      th = theta(sp)
      o = 3 * (sp - 1)
      mxx = (1 + z(o + 1)) / (2 * th); myy = (1 + z(o + 2)) / (2 * th)
      mzz = (1 - z(o + 1) - z(o + 2)) / (2 * th); mxy = z(o + 3) / (2 * th)
      stream = [2 * mxy, 0.0_dp, 0.0_dp, myy, &
                4 * (1 + z(6 + sp)) * ((mxx + myy + mzz) * mxy + 2 * (mxx * mxy + mxy * myy))]
      o = 5 * (sp - 1)
      R(o + 1:o + 4) = 2 * th * (z(9) * stream(1:4) - coll(1:4, sp))
      R(o + 5) = th**2 * (z(9) * stream(5) - coll(5, sp))
    end do
  end subroutine scale_mixture_residuals

end module granf_gaussian_pairs
