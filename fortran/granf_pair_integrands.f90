! generated from theory/gaussian_pairs.py by theory/codegen.py (SymPy 1.14.0) — do not edit
!> The tilted covariance Lambda_u of Eq. (G2) and the integrands E_u[P] of Eq. (G1),
!> the exact collision integrals of two anisotropic Gaussians: granf/_gaussian_pairs.py's
!> tilted_covariance and tilted_integrands, in Fortran.
module granf_pair_integrands
  use granf_kinds, only: dp, pi
  implicit none
  private
  public :: tilted_covariance, tilted_integrands, n_keys, n_entries

  integer, parameter :: n_keys = 5        ! h = xx, yy, zz, xy, V4
  integer, parameter :: n_entries = 13    ! L_ab of Lambda_u (Eq. G2), in the order of L below

contains

  !> L(i, 1:n_entries) = (L00, L01, L03, L04, L11, L13, L14, L22, L25, L33, L34, L44, L55) of Lambda_u and
  !> L(i, n_entries + 1) = det(I + 2u^2 Sg) at nodes(i) = 2u^2, for S1 = s1 and Sg = sg
  !> given by their entries (xx, yy, zz, xy).
  pure subroutine tilted_covariance(n, s1, sg, nodes, L)
    integer, intent(in) :: n
    real(dp), intent(in) :: s1(4), sg(4), nodes(n)
    real(dp), intent(out) :: L(n, n_entries + 1)
    real(dp) :: a_xx, a_yy, a_zz, a_xy, g_xx, g_yy, g_zz, g_xy, u2
    real(dp) :: t0, t1, t2, t3, t4, t5, t6, t7, t8, t9, t10, t11, t12, t13, t14, t15
    real(dp) :: t16, t17, t18, t19, t20, t21, t22, t23, t24, t25, t26, t27, t28
    integer :: i
    a_xx = s1(1)
    a_yy = s1(2)
    a_zz = s1(3)
    a_xy = s1(4)
    g_xx = sg(1)
    g_yy = sg(2)
    g_zz = sg(3)
    g_xy = sg(4)
    do i = 1, n
      u2 = nodes(i)
      t0 = g_xx*u2
      t1 = g_yy*u2
      t2 = g_xy**2
      t3 = u2**2
      t4 = t2*t3
      t5 = g_xx*t3
      t6 = g_yy*t5
      t7 = t0 + t1 - t4 + t6
      t8 = 1d0/(t7 + 1)
      t9 = a_xx**2
      t10 = a_xy**2
      t11 = t10*u2
      t12 = a_xx*t1
      t13 = g_yy*t3
      t14 = g_xy*t3
      t15 = a_xx*t14
      t16 = a_xy*t1
      t17 = a_xy*u2
      t18 = a_xy*a_yy
      t19 = a_xy*t0 + a_xy
      t20 = -g_xy*t17
      t21 = g_xy*u2
      t22 = a_yy**2
      t23 = a_yy*t0
      t24 = g_zz*u2 + 1
      t25 = 1d0/t24
      t26 = a_zz*t25
      t27 = g_yy*t0 - t2*u2
      t28 = g_zz*u2**3
      L(i, 1) = -t8*(-a_xx*t0 + a_xx*t4 - a_xx*t6 - a_xx - 2*a_xy*t15 + t10*t5 &
            + t11 - t12 + t13*t9 + t9*u2)
      L(i, 2) = t8*(-a_xx*a_xy*t13 - a_xx*t17 - a_xy*t4 + a_xy*t6 + a_yy*t15 - &
            a_yy*t17 + t10*t14 + t16 - t18*t5 + t19)
      L(i, 3) = t8*(a_xx + t12 + t20)
      L(i, 4) = t8*(-a_xx*t21 + t19)
      L(i, 5) = -t8*(-a_yy*t1 + a_yy*t4 - a_yy*t6 - a_yy + t10*t13 + t11 - 2* &
            t14*t18 + t22*t5 + t22*u2 - t23)
      L(i, 6) = t8*(a_xy - a_yy*t21 + t16)
      L(i, 7) = t8*(a_yy + t20 + t23)
      L(i, 8) = t26*(-a_zz*u2 + t24)
      L(i, 9) = t26
      L(i, 10) = t8*(g_xx + t27)
      L(i, 11) = g_xy*t8
      L(i, 12) = t8*(g_yy + t27)
      L(i, 13) = g_zz*t25
      L(i, 14) = g_xx*g_yy*t28 + g_zz*t13 + g_zz*t5 - t2*t28 + t24 + t7
    end do
  end subroutine tilted_covariance

  !> E_u[P_h] for h in (xx, yy, zz, xy, V4) at n points (the u-rule's nodes):
  !> L(i, :) = (L00, L01, L03, L04, L11, L13, L14, L22, L25, L33, L34, L44, L55)
  !> (0-2 V1, 3-5 g), k = mu_ji (1 + alpha_ij). One loop over the points, so that
  !> the compiler vectorises it.
  pure subroutine tilted_integrands(n, L, k, h)
    integer, intent(in) :: n
    real(dp), intent(in) :: L(n, n_entries), k
    real(dp), intent(out) :: h(n, n_keys)
    real(dp) :: L00, L01, L03, L04, L11, L13, L14, L22, L25, L33, L34, L44, L55
    real(dp) :: t0, t1, t2, t3, t4, t5, t6, t7, t8, t9, t10, t11, t12, t13, t14, t15
    real(dp) :: t16, t17, t18, t19, t20, t21, t22, t23, t24, t25, t26, t27, t28, t29, t30, t31
    real(dp) :: t32, t33, t34, t35, t36, t37, t38, t39, t40, t41, t42, t43, t44, t45, t46, t47
    real(dp) :: t48, t49, t50, t51, t52, t53, t54, t55, t56, t57
    integer :: i
    do i = 1, n
      L00 = L(i, 1)
      L01 = L(i, 2)
      L03 = L(i, 3)
      L04 = L(i, 4)
      L11 = L(i, 5)
      L13 = L(i, 6)
      L14 = L(i, 7)
      L22 = L(i, 8)
      L25 = L(i, 9)
      L33 = L(i, 10)
      L34 = L(i, 11)
      L44 = L(i, 12)
      L55 = L(i, 13)
      t0 = L04*L34
      t1 = 3*L33
      t2 = L44 + t1
      t3 = L55 + t2
      t4 = L03*t3
      t5 = 12*L33
      t6 = 5*L44
      t7 = 5*L55
      t8 = 3*L44
      t9 = 2*L55
      t10 = L44*(t8 + t9)
      t11 = L55**2
      t12 = 3*t11
      t13 = L34**2
      t14 = t12 + 10*t13
      t15 = (1.0d0/12.0d0)*k
      t16 = k*pi
      t17 = t6 + t9
      t18 = 12*L44
      t19 = L55 + t8
      t20 = L33 + t19
      t21 = L14*t20
      t22 = 2*L13
      t23 = L34*t22 + t21
      t24 = 3*L55
      t25 = L33 + t24
      t26 = L25*(L44 + t25)
      t27 = 4*t13
      t28 = 12*t11
      t29 = 2*L44
      t30 = t1 + t29
      t31 = L03*L34
      t32 = L14*L34
      t33 = L04*t20
      t34 = L13*t3
      t35 = t1 + t19
      t36 = L22*L34
      t37 = 3*L14
      t38 = L25 + t37
      t39 = L13*L34
      t40 = 2*L25**2
      t41 = 2*L14
      t42 = 2*L03
      t43 = 2*L04
      t44 = 6*L34
      t45 = 11*L33
      t46 = 11*L44
      t47 = L25*t44
      t48 = 8*L55
      t49 = t46 + t48
      t50 = 3*L25
      t51 = 11*L55
      t52 = 22*t13 + t28
      t53 = t46 + t51
      t54 = 16*t35
      t55 = 5*L33
      t56 = t12 + 12*t13
      t57 = t10 + t56
      h(i, 1) = -t16*(2*t0 - t15*(L33*(t5 + t6 + t7) + t10 + t14) + t4)
      h(i, 2) = -t16*(-t15*(L33*(t1 + t17) + L44*(t18 + t7) + t14) + t23)
      h(i, 3) = -t16*(-t15*(L33*(t30 + t7) + L44*(t7 + t8) + t27 + t28) + t26)
      h(i, 4) = -t16*(-1.0d0/4.0d0*L34*k*t35 + t31 + t32 + (1.0d0/2.0d0)*t33 + &
            (1.0d0/2.0d0)*t34)
      h(i, 5) = t16*(-2*L00*(6*t0 + t23 + t26 + 3*t4) - 4*L01*(2*t31 + 2*t32 + &
            t33 + t34) - 4*L04*(L04*t38 + L11*L34 + L14*t22 + t36) - 2*L11*(3 &
            *t21 + t26 + 6*t39) - 4*L13*(L13*t38 + t36) - 6*L22*t26 - 12*L25 &
            **3 + (1.0d0/3.0d0)*k*(L00*(L33*(21*L33 + t53) + 4*t10 + t52) + &
            L01*t35*t44 + L11*(L33*(t49 + t5) + L44*(21*L44 + t51) + t52) + &
            L22*(L33*(8*L44 + t5 + t51) + L44*(t18 + t51) + 21*t11 + 16*t13) &
            + k*(-4*L03*(t1*(t29 + t55 + t9) + t57) - 4*L14*(L33*(6*L44 + t1 &
            + t9) + t17*t8 + t56) - 4*L25*(L33*(6*L55 + t30) + 15*t11 + t27 + &
            t8*(L44 + t9)) + 3*k*(L33*(L33*(t24 + t55 + t8) + t57) + L44*(L44 &
            *(t24 + t6) + t12) + 5*L55**3 + t19*t27) - t0*t54 - t39*t54) + &
            t22*(L13*(24*L33 + t49) + 44*t32 + t47) + t40*(42*L55 + t45 + t46 &
            ) + t41*(L14*(42*L44 + t45 + t51) + t50*(t25 + t8)) + t42*(L03*( &
            42*L33 + t53) + 44*t0 + t35*t37 + 18*t39 + t50*(t2 + t24)) + t43* &
            (L04*(24*L44 + t45 + t48) + 3*L13*t35 + 18*t32 + t47)) - t41*(L22 &
            *t20 + t38*t41 + t40) - t42*(L11*t3 + 6*L13**2 + 2*L14**2 + L22* &
            t3 + t40 + t42*(3*L03 + L14 + L25) + t43*(3*L04 + t22)))
    end do
  end subroutine tilted_integrands

end module granf_pair_integrands
