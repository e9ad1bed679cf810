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
  use granf_pair_integrands, only: tilted_covariance, tilted_integrands, n_keys, n_entries, &
                                   tilted_covariance_derivatives, tilted_integrands_derivatives, &
                                   n_covariance_derivatives, n_integrand_derivatives, covariance_output, &
                                   covariance_input, integrand_key, integrand_entry
  implicit none
  private
  public :: pair_integrals, two_point_rule, scale_mixture_collisions, scale_mixture_residuals, &
            pair_integrals_jacobian, scale_mixture_jacobian

  !> Where a2 is below this the Jacobian is taken at a2 = this: the two-point
  !> rule's derivatives go as 1/sqrt(a2) and their terms cancel to about
  !> 1e-16/sqrt(a2) (granf.theory.scale_mixture._A2_SHIFT, the same).
  real(dp), parameter :: a2_shift = 1e-11_dp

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

  !> I[h] as pair_integrals, and its exact derivatives in the entries of s1
  !> (d1(:, e)) and of s2 (d2(:, e)): the chain rule through the generated
  !> derivatives of Lambda_u, det and the integrands at every node, the
  !> rule's own scale c2 = 3/(2 tr Sg) included (the compiled path of
  !> granf/theory/gaussian_pairs.py's pair_integrals_jacobian_of_components).
  pure subroutine pair_integrals_jacobian(s1, s2, k, t, wt, out, d1, d2)
    real(dp), intent(in) :: s1(4), s2(4), k, t(:), wt(:)
    real(dp), intent(out) :: out(n_keys), d1(n_keys, 4), d2(n_keys, 4)
    real(dp) :: c2, sg(4), dx(n_keys, 9)
    real(dp), dimension(size(t)) :: u2, weight
    real(dp) :: L(size(t), n_entries + 1), h(size(t), n_keys), D(size(t), n_covariance_derivatives), &
                dh(size(t), n_integrand_derivatives), dL(size(t), n_entries + 1, 9), g(size(t), n_keys, 9)
    integer :: c, m, x, e, n
    n = size(t)
    sg = s1 + s2
    c2 = 1.5_dp / (sg(1) + sg(2) + sg(3))
    u2 = 2 * c2 * t
    call tilted_covariance(n, s1, sg, u2, L)
    call tilted_integrands(n, L(:, 1:n_entries), k, h)
    call tilted_covariance_derivatives(n, s1, sg, u2, D)
    call tilted_integrands_derivatives(n, L(:, 1:n_entries), k, dh)
    weight = wt * sqrt(c2 / L(:, n_entries + 1))
    dL = 0.0_dp
    do c = 1, n_covariance_derivatives
      dL(:, covariance_output(c), covariance_input(c)) = D(:, c)
    end do
    ! d(h / sqrt(det))/dx * sqrt(det), at fixed c2, for x = s1's entries, sg's and the node 2u^2
    do x = 1, 9
      do m = 1, n_keys
        g(:, m, x) = -0.5_dp * dL(:, n_entries + 1, x) / L(:, n_entries + 1) * h(:, m)
      end do
    end do
    do c = 1, n_integrand_derivatives
      m = integrand_key(c)
      e = integrand_entry(c)
      do x = 1, 9
        g(:, m, x) = g(:, m, x) + dh(:, c) * dL(:, e, x)
      end do
    end do
    do m = 1, n_keys
      out(m) = sum(weight * h(:, m))
      do x = 1, 8
        dx(m, x) = sum(weight * g(:, m, x))
      end do
      dx(m, 9) = sum(weight * g(:, m, 9) * 2 * t) + 0.5_dp / c2 * out(m)   ! d/dc2: u2 = 2 c2 t, weight ~ sqrt(c2)
    end do
    do e = 1, 4                        ! sg = s1 + s2; c2 moves with its trace
      d2(:, e) = dx(:, 4 + e)
      if (e < 4) d2(:, e) = d2(:, e) - c2**2 / 1.5_dp * dx(:, 9)
      d1(:, e) = dx(:, e) + d2(:, e)
    end do
    out = out * (2 / sqrt(pi))
    d1 = d1 * (2 / sqrt(pi))
    d2 = d2 * (2 / sqrt(pi))
  end subroutine pair_integrals_jacobian

  !> d/d a2 of two_point_rule's w, ea, eb (a2 > 0: singular at 0).
  elemental subroutine two_point_rule_derivatives(a2, dw, dea, deb)
    real(dp), intent(in) :: a2
    real(dp), intent(out) :: dw, dea, deb
    real(dp) :: r, dr, root, droot, eb
    r = 4 * a2 / (1 - a2)
    dr = 4 / (1 - a2)**2
    root = sqrt(r * r + 4 * a2)
    droot = (r * dr + 2) / root
    eb = (r - root) / 2
    dea = (dr + droot) / 2
    deb = (dr - droot) / 2
    dw = (eb * droot - deb * root) / root**2
  end subroutine two_point_rule_derivatives

  !> R (scale_mixture_residuals) and its exact Jacobian J(:, c) in every
  !> unknown z(c) (log gamma's column through theta_i, with dtheta_i = its
  !> derivative): the chain rule through the two-point rule, the populations'
  !> covariances and pair_integrals_jacobian (the compiled path of
  !> granf/theory/scale_mixture.py's residuals_and_jacobian; every a2 >= 0).
  pure subroutine scale_mixture_jacobian(z, theta, dtheta, k, factor, t, wt, R, J)
    real(dp), intent(in) :: z(10), theta(2), dtheta(2), k(2, 2), factor(2, 2), t(:), wt(:)
    real(dp), intent(out) :: R(10), J(10, 10)
    real(dp) :: share(2, 2), dshare(2, 2), e(2, 2), de(2, 2), base(4, 2), s(4, 2, 2), ds(4, 10, 2, 2)
    real(dp) :: coll(n_keys, 2), dcoll(n_keys, 10, 2), I(n_keys), d1(n_keys, 4), d2(n_keys, 4), dI(n_keys, 10)
    real(dp) :: wgt, dwgt(10), q, th, dth, mxx, myy, mxy, a2, stream(n_keys), dstream(n_keys, 5), pre(n_keys), &
                dpre(n_keys)
    real(dp), parameter :: dbase(4, 3) = reshape([1.0_dp, 0.0_dp, -1.0_dp, 0.0_dp, 0.0_dp, 1.0_dp, -1.0_dp, 0.0_dp, &
                                                  0.0_dp, 0.0_dp, 0.0_dp, 1.0_dp], [4, 3])
    integer :: sp, p, jj, qq, o, c, cols(5)
    call scale_mixture_residuals(z, theta, k, factor, t, wt, R)
    ds = 0.0_dp
    do sp = 1, 2
      a2 = max(z(6 + sp), a2_shift)
      call two_point_rule(a2, share(1, sp), e(1, sp), e(2, sp))
      call two_point_rule_derivatives(a2, dshare(1, sp), de(1, sp), de(2, sp))
      share(2, sp) = 1 - share(1, sp)
      dshare(2, sp) = -dshare(1, sp)
      o = 3 * (sp - 1)
      base(:, sp) = [1 + z(o + 1), 1 + z(o + 2), 1 - z(o + 1) - z(o + 2), z(o + 3)] / (2 * theta(sp))
      do p = 1, 2
        s(:, p, sp) = (1 + e(p, sp)) * base(:, sp)
        do c = 1, 3
          ds(:, o + c, p, sp) = (1 + e(p, sp)) * dbase(:, c) / (2 * theta(sp))
        end do
        ds(:, 6 + sp, p, sp) = de(p, sp) * base(:, sp)
        ds(:, 10, p, sp) = -s(:, p, sp) * (dtheta(sp) / theta(sp))
      end do
    end do
    coll = 0.0_dp
    dcoll = 0.0_dp
    do sp = 1, 2
      do p = 1, 2
        do jj = 1, 2
          do qq = 1, 2
            call pair_integrals_jacobian(s(:, p, sp), s(:, qq, jj), k(sp, jj), t, wt, I, d1, d2)
            wgt = share(p, sp) * share(qq, jj) * factor(sp, jj)
            dwgt = 0.0_dp
            dwgt(6 + sp) = dwgt(6 + sp) + dshare(p, sp) * share(qq, jj) * factor(sp, jj)
            dwgt(6 + jj) = dwgt(6 + jj) + share(p, sp) * dshare(qq, jj) * factor(sp, jj)
            dI = matmul(d1, ds(:, :, p, sp)) + matmul(d2, ds(:, :, qq, jj))
            coll(:, sp) = coll(:, sp) + wgt * I
            do c = 1, 10
              dcoll(:, c, sp) = dcoll(:, c, sp) + dwgt(c) * I + wgt * dI(:, c)
            end do
          end do
        end do
      end do
    end do
    do sp = 1, 2
      th = theta(sp)
      dth = dtheta(sp)
      o = 3 * (sp - 1)
      a2 = z(6 + sp)
      q = 1 / (2 * th)
      mxx = (1 + z(o + 1)) * q
      myy = (1 + z(o + 2)) * q
      mxy = z(o + 3) * q
      stream = [2 * mxy, 0.0_dp, 0.0_dp, myy, 4 * (1 + a2) * mxy * (3 * q + 2 * mxx + 2 * myy)]
      ! columns C_xx, C_yy, C_xy, a2, log gamma (M ~ 1/theta, <V^2 V_x V_y> ~ 1/theta^2)
      dstream = 0.0_dp
      dstream(5, 1) = 4 * (1 + a2) * mxy * 2 * q
      dstream(4, 2) = q
      dstream(5, 2) = 4 * (1 + a2) * mxy * 2 * q
      dstream(1, 3) = 2 * q
      dstream(5, 3) = 4 * (1 + a2) * q * (3 * q + 2 * mxx + 2 * myy)
      dstream(5, 4) = stream(5) / (1 + a2)
      dstream(:, 5) = [-stream(1), 0.0_dp, 0.0_dp, -stream(4), -2 * stream(5)] * (dth / th)
      pre = [2 * th, 2 * th, 2 * th, 2 * th, th**2]
      dpre = [2 * dth, 2 * dth, 2 * dth, 2 * dth, 2 * th * dth]
      o = 5 * (sp - 1)
      do c = 1, 10
        J(o + 1:o + 5, c) = -pre * dcoll(:, c, sp)
      end do
      cols = [3 * (sp - 1) + 1, 3 * (sp - 1) + 2, 3 * (sp - 1) + 3, 6 + sp, 10]
      do c = 1, 5
        J(o + 1:o + 5, cols(c)) = J(o + 1:o + 5, cols(c)) + pre * z(9) * dstream(:, c)
      end do
      J(o + 1:o + 5, 10) = J(o + 1:o + 5, 10) + dpre * (z(9) * stream - coll(:, sp))
      J(o + 1:o + 5, 9) = pre * stream
    end do
  end subroutine scale_mixture_jacobian

end module granf_gaussian_pairs
