! generated from theory/gaussian_pairs.py by theory/codegen.py (SymPy 1.14.0) — do not edit
!> The tilted covariance Lambda_u of Eq. (G2) and the integrands E_u[P] of Eq. (G1),
!> the exact collision integrals of two anisotropic Gaussians: granf/_gaussian_pairs.py's
!> tilted_covariance and tilted_integrands, in Fortran.
module granf_pair_integrands
  use granf_kinds, only: dp, pi
  implicit none
  private
  public :: tilted_covariance, tilted_integrands, n_keys, n_entries, tilted_covariance_derivatives, &
            tilted_integrands_derivatives, n_covariance_derivatives, n_integrand_derivatives, &
            covariance_output, covariance_input, integrand_key, integrand_entry

  integer, parameter :: n_keys = 5        ! h = xx, yy, zz, xy, V4
  integer, parameter :: n_entries = 13    ! L_ab of Lambda_u (Eq. G2), in the order of L below
  !> The columns of tilted_covariance_derivatives: output (1-13 the L of
  !> tilted_covariance, 14 det) and input (1-4 s1, 5-8 sg, 9 the node 2u^2).
  integer, parameter :: n_covariance_derivatives = 68
  integer, parameter :: covariance_output(68) = [ &
    1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 6, 6, &
    6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 8, 8, 8, 9, 9, 9, 10, 10, 10, 10, 11, 11, 11, 11, 12, 12, 12, 12, 13, &
    13, 14, 14, 14, 14, 14 ]
  integer, parameter :: covariance_input(68) = [ &
    1, 4, 5, 6, 8, 9, 1, 2, 4, 5, 6, 8, 9, 1, 4, 5, 6, 8, 9, 1, 4, 5, 6, 8, 9, 2, 4, 5, 6, 8, 9, 2, 4, &
    5, 6, 8, 9, 2, 4, 5, 6, 8, 9, 3, 7, 9, 3, 7, 9, 5, 6, 8, 9, 5, 6, 8, 9, 5, 6, 8, 9, 7, 9, 5, 6, 7, &
    8, 9 ]
  !> The columns of tilted_integrands_derivatives: key (1-5) and entry of L (1-13).
  integer, parameter :: n_integrand_derivatives = 38
  integer, parameter :: integrand_key(38) = [ &
    1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, &
    5, 5, 5, 5, 5 ]
  integer, parameter :: integrand_entry(38) = [ &
    3, 4, 10, 11, 12, 13, 6, 7, 10, 11, 12, 13, 9, 10, 11, 12, 13, 3, 4, 6, 7, 10, 11, 12, 13, 1, 2, 3, &
    4, 5, 6, 7, 8, 9, 10, 11, 12, 13 ]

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

  !> D(i, c): the c-th nonzero partial derivative of tilted_covariance's outputs at nodes(i)
  !> (covariance_output, covariance_input).
  pure subroutine tilted_covariance_derivatives(n, s1, sg, nodes, D)
    integer, intent(in) :: n
    real(dp), intent(in) :: s1(4), sg(4), nodes(n)
    real(dp), intent(out) :: D(n, n_covariance_derivatives)
    real(dp) :: a_xx, a_yy, a_zz, a_xy, g_xx, g_yy, g_zz, g_xy, u2
    real(dp) :: t0, t1, t2, t3, t4, t5, t6, t7, t8, t9, t10, t11, t12, t13, t14, t15
    real(dp) :: t16, t17, t18, t19, t20, t21, t22, t23, t24, t25, t26, t27, t28, t29, t30, t31
    real(dp) :: t32, t33, t34, t35, t36, t37, t38, t39, t40, t41, t42, t43, t44, t45, t46, t47
    real(dp) :: t48, t49, t50, t51, t52, t53, t54, t55, t56, t57, t58, t59, t60, t61, t62, t63
    real(dp) :: t64, t65, t66, t67, t68, t69, t70, t71, t72, t73, t74, t75, t76, t77, t78, t79
    real(dp) :: t80, t81, t82, t83, t84, t85, t86, t87, t88, t89, t90, t91, t92, t93, t94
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
      t1 = g_xy**2
      t2 = u2**2
      t3 = t1*t2
      t4 = g_xx*g_yy*t2
      t5 = g_yy*u2
      t6 = t5 + 1
      t7 = t0 - t3 + t4 + t6
      t8 = 1d0/t7
      t9 = a_xx*u2
      t10 = 2*t9
      t11 = a_xx*g_yy*t2
      t12 = a_xy*g_xy
      t13 = 2*t12
      t14 = t13*t2
      t15 = t14 + t7
      t16 = a_xy*t0 + a_xy
      t17 = -g_xy*t9 + t16
      t18 = t8*u2
      t19 = t17*t18
      t20 = a_xy**2
      t21 = t20*u2
      t22 = -t21
      t23 = a_xx**2
      t24 = a_xx*t5
      t25 = g_yy*t2
      t26 = t2*t20
      t27 = a_xx*a_xy
      t28 = g_xy*t2
      t29 = 2*t28
      t30 = -a_xx*g_xx*t25 - a_xx*t0 + a_xx*t3 - a_xx + g_xx*t26 + t21 + t23* &
            t25 + t23*u2 - t24 - t27*t29
      t31 = t6*t8
      t32 = a_xx + t24
      t33 = t0 + 1
      t34 = t33 - t9
      t35 = t33*t8
      t36 = a_xy - g_xy
      t37 = t2*t8
      t38 = 2*t37
      t39 = -a_xx*g_yy
      t40 = 2*t5
      t41 = 2*t0
      t42 = g_yy*t0
      t43 = t1*u2
      t44 = 2*t43
      t45 = g_xx + g_yy + 2*t42 - t44
      t46 = a_xy*t5
      t47 = a_yy*u2
      t48 = a_xy - g_xy*t47 + t46
      t49 = t18*t48
      t50 = a_yy*g_xx
      t51 = t2*t50
      t52 = -t47 + t6
      t53 = a_xx*a_yy
      t54 = a_xy*g_xx
      t55 = a_xy*a_yy
      t56 = g_xx*t2
      t57 = -a_xy*t11 - a_xy*t3 - a_xy*t47 - a_xy*t9 + g_xy*t26 + t16 + t25* &
            t54 + t28*t53 + t46 - t55*t56
      t58 = g_xy*t8
      t59 = -t54
      t60 = a_xy*g_yy
      t61 = -t60
      t62 = a_yy*g_xy
      t63 = t45*t8
      t64 = g_xy*t18
      t65 = -t64
      t66 = -t12*u2
      t67 = t32 + t66
      t68 = t7**(-2)
      t69 = t68*u2
      t70 = t6*t69
      t71 = t33*t69
      t72 = 2*t47
      t73 = a_yy**2
      t74 = a_yy*t0
      t75 = a_yy*t3 - a_yy*t5 - a_yy + g_yy*t26 + t21 - t25*t50 - t29*t55 + &
            t56*t73 + t73*u2 - t74
      t76 = a_yy + t74
      t77 = -t50
      t78 = t66 + t76
      t79 = g_zz*u2
      t80 = t79 + 1
      t81 = 1d0/t80
      t82 = a_zz*u2
      t83 = t81*(t80 - t82)
      t84 = t80**(-2)
      t85 = t42 - t43
      t86 = g_xx + t85
      t87 = t18*t86 - 1
      t88 = 2*t64
      t89 = -g_xx*g_yy + t1
      t90 = g_xy*t68
      t91 = t90*u2
      t92 = g_yy + t85
      t93 = t18*t92 - 1
      t94 = 3*g_zz
      D(i, 1) = t8*(-t10 - 2*t11 + t15)
      D(i, 2) = -2*t19
      D(i, 3) = t18*(t22 + t30*t31 + t32)
      D(i, 4) = t18*(a_xx*t34 + t30*t35)
      D(i, 5) = t38*(a_xx*t36 - g_xy*t30*t8)
      D(i, 6) = t8*(4*a_xx*a_xy*g_xy*u2 + 2*a_xx*g_xx*g_yy*u2 + a_xx*g_xx - t1 &
            *t10 - t20*t41 - t20 - t23*t40 - t23 + t30*t45*t8 - t39)
      D(i, 7) = -t49
      D(i, 8) = -t19
      D(i, 9) = -t8*(-t0 + t11 - t14 + t3 - t4 + t47 - t5 + t51 + t9 - 1)
      D(i, 10) = t18*(a_xy*t52 - t31*t57)
      D(i, 11) = t18*(a_xy*t34 - t35*t57)
      D(i, 12) = t37*(-t13 + t20 + t53 + 2*t57*t58)
      D(i, 13) = -t8*(a_xy*t44 - 2*g_xy*t21 - t10*t62 + t27*t40 + t27 + t41* &
            t55 - t41*t60 + t55 + t57*t63 + t59 + t61)
      D(i, 14) = t31
      D(i, 15) = t65
      D(i, 16) = -t67*t70
      D(i, 17) = t18*(a_xx - t35*t67)
      D(i, 18) = t18*(-a_xy + 2*g_xy*t67*t8*u2)
      D(i, 19) = t8*(-t12 - t39 - t63*t67)
      D(i, 20) = t65
      D(i, 21) = t35
      D(i, 22) = t18*(a_xy - t17*t31)
      D(i, 23) = -t17*t71
      D(i, 24) = t18*(-a_xx + 2*g_xy*t17*t8*u2)
      D(i, 25) = -t8*(a_xx*g_xy + t17*t63 + t59)
      D(i, 26) = t8*(t15 - 2*t51 - t72)
      D(i, 27) = -2*t49
      D(i, 28) = t18*(a_yy*t52 + t31*t75)
      D(i, 29) = t18*(t22 + t35*t75 + t76)
      D(i, 30) = t38*(a_yy*t36 - t58*t75)
      D(i, 31) = t8*(4*a_xy*a_yy*g_xy*u2 + 2*a_yy*g_xx*g_yy*u2 + a_yy*g_yy - &
            t1*t72 - t20*t40 - t20 - t41*t73 + t45*t75*t8 - t73 - t77)
      D(i, 32) = t65
      D(i, 33) = t31
      D(i, 34) = -t48*t70
      D(i, 35) = t18*(a_xy - t35*t48)
      D(i, 36) = t18*(-a_yy + 2*g_xy*t48*t8*u2)
      D(i, 37) = t8*(-t48*t63 - t61 - t62)
      D(i, 38) = t35
      D(i, 39) = t65
      D(i, 40) = t18*(a_yy - t31*t78)
      D(i, 41) = -t71*t78
      D(i, 42) = t18*(-a_xy + 2*g_xy*t78*t8*u2)
      D(i, 43) = -t8*(t12 + t63*t78 + t77)
      D(i, 44) = t81*(t80 - 2*t82)
      D(i, 45) = t81*t82*(1 - t83)
      D(i, 46) = -a_zz*t81*(a_zz + g_zz*t83 - g_zz)
      D(i, 47) = t81
      D(i, 48) = -t82*t84
      D(i, 49) = -a_zz*g_zz*t84
      D(i, 50) = -t31*t87
      D(i, 51) = t18*(g_xx - t35*t86)
      D(i, 52) = t87*t88
      D(i, 53) = t8*(-t63*t86 - t89)
      D(i, 54) = -t6*t91
      D(i, 55) = -t33*t91
      D(i, 56) = t8*(2*t3*t8 + 1)
      D(i, 57) = -t45*t90
      D(i, 58) = t18*(g_yy - t31*t92)
      D(i, 59) = -t35*t93
      D(i, 60) = t88*t93
      D(i, 61) = t8*(-t63*t92 - t89)
      D(i, 62) = t81*(-t79*t81 + 1)
      D(i, 63) = -g_zz**2*t84
      D(i, 64) = u2*(g_zz*t25 + t6 + t79)
      D(i, 65) = u2*(g_zz*t56 + t33 + t79)
      D(i, 66) = t7*u2
      D(i, 67) = -t29*t80
      D(i, 68) = g_zz*t40 + g_zz*t41 + g_zz - t3*t94 + t4*t94 + t45
    end do
  end subroutine tilted_covariance_derivatives

  !> dh(i, c): the c-th nonzero partial derivative of tilted_integrands at the point L(i, :)
  !> (integrand_key, integrand_entry).
  pure subroutine tilted_integrands_derivatives(n, L, k, dh)
    integer, intent(in) :: n
    real(dp), intent(in) :: L(n, n_entries), k
    real(dp), intent(out) :: dh(n, n_integrand_derivatives)
    real(dp) :: L00, L01, L03, L04, L11, L13, L14, L22, L25, L33, L34, L44, L55
    real(dp) :: t0, t1, t2, t3, t4, t5, t6, t7, t8, t9, t10, t11, t12, t13, t14, t15
    real(dp) :: t16, t17, t18, t19, t20, t21, t22, t23, t24, t25, t26, t27, t28, t29, t30, t31
    real(dp) :: t32, t33, t34, t35, t36, t37, t38, t39, t40, t41, t42, t43, t44, t45, t46, t47
    real(dp) :: t48, t49, t50, t51, t52, t53, t54, t55, t56, t57, t58, t59, t60, t61, t62, t63
    real(dp) :: t64, t65, t66, t67, t68, t69, t70, t71, t72, t73, t74, t75, t76, t77, t78, t79
    real(dp) :: t80, t81, t82, t83, t84, t85, t86, t87, t88, t89, t90, t91, t92, t93, t94, t95
    real(dp) :: t96, t97, t98, t99, t100, t101, t102, t103, t104, t105, t106, t107, t108, t109, t110, t111
    real(dp) :: t112, t113, t114, t115, t116, t117, t118, t119, t120, t121, t122, t123, t124, t125, t126, t127
    real(dp) :: t128, t129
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
      t0 = 3*L33
      t1 = L55 + t0
      t2 = k*pi
      t3 = t2*(L44 + t1)
      t4 = L34*k
      t5 = pi*t4
      t6 = -2*t5
      t7 = 3*L03
      t8 = 24*L33
      t9 = 5*L44
      t10 = 5*L55
      t11 = (1.0d0/12.0d0)*k
      t12 = 2*L04
      t13 = -5.0d0/3.0d0*t4
      t14 = 5*L33
      t15 = 6*L44
      t16 = 2*L55
      t17 = 2*L44
      t18 = 6*L55
      t19 = 3*L44
      t20 = t2*(L33 + L55 + t19)
      t21 = 6*L33
      t22 = 2*L13
      t23 = 3*L14
      t24 = 24*L44
      t25 = 2*L33
      t26 = 3*L55
      t27 = 24*L55
      t28 = -t5
      t29 = 6*L13
      t30 = 3*t4
      t31 = -t30
      t32 = (1.0d0/4.0d0)*t2
      t33 = t1 + t19
      t34 = 6*L04
      t35 = L04*L34
      t36 = L03*L33
      t37 = L33**2
      t38 = 8*L55
      t39 = L44**2
      t40 = 11*L33
      t41 = L55*t40 + 12*t39
      t42 = L55**2
      t43 = L34**2
      t44 = L44*t40 + 12*t42 + 22*t43
      t45 = (1.0d0/3.0d0)*k
      t46 = L25*t17 + L25*t18 + L25*t25
      t47 = 4*L34
      t48 = L13*t47 + L14*t15 + L14*t16 + L14*t25
      t49 = t33*t4
      t50 = L04*t15 + L13*t16 + L13*t21 + L55*t12
      t51 = 2*t2
      t52 = L03**2
      t53 = L11*L55
      t54 = L22*L44
      t55 = L00*L33
      t56 = 22*L03
      t57 = 18*L34
      t58 = 9*L14
      t59 = L44*t58
      t60 = 9*L25
      t61 = L55*t60
      t62 = L33*t18 + 3*t39
      t63 = L33*t15 + 3*t42 + 12*t43
      t64 = L44*t16 + 15*t37 + t62 + t63
      t65 = 2*k
      t66 = L14**2
      t67 = L11*L44
      t68 = 4*L03
      t69 = L00*t26 + L22*t0 + L25*t68 + 2*t66 + t67
      t70 = L25**2
      t71 = L04**2
      t72 = L13**2
      t73 = L22*L55
      t74 = 4*L04
      t75 = L00*t19 + L01*t47 + L11*t0 + L13*t74 + L14*t68 + 2*t70 + 6*t71 + 6 &
            *t72 + t73
      t76 = 2*L34
      t77 = 4*L13
      t78 = 6*L34
      t79 = 12*L04
      t80 = 9*L13
      t81 = 16*L55
      t82 = L04*L33
      t83 = 44*L34
      t84 = L04*L44
      t85 = L25*t78 - 8*t49
      t86 = L01*t16 + L22*t76
      t87 = 12*L13
      t88 = L14*L44
      t89 = 11*L44*L55 + 12*t37
      t90 = L03*t16 + L03*t17 + L03*t21 + L04*t47
      t91 = 22*L44
      t92 = 48*L13
      t93 = L00*L55
      t94 = L22*L33
      t95 = 9*t36
      t96 = 9*L03
      t97 = 22*L14
      t98 = L55*t15 + 3*t37
      t99 = L33*t16 + 15*t39 + t63 + t98
      t100 = L14*L25
      t101 = L11*t26 + L22*t19 + 4*t100 + 2*t52 + t55
      t102 = L25*L55
      t103 = 8*L44
      t104 = L00*L44
      t105 = L11*L33
      t106 = L25*L33
      t107 = L33*t17 + 15*t42 + 4*t43 + t62 + t98
      t108 = 6*L03
      t109 = 18*L03
      t110 = 3*k
      t111 = L03*t27 + L14*t24 + L25*t8
      t112 = L03*t24 + L14*t8 + L25*t27 + L34*t92 + 48*t35
      t113 = L25*t109 + 22*t66 + 11*t67
      t114 = 18*L04
      t115 = L01*t57 + L13*t114 + L14*t109 + 22*t70 + 11*t73
      t116 = 2*L00
      t117 = 2*L11
      t118 = 6*L25
      t119 = L22*t118 + L25*t116 + L25*t117
      t120 = 2*L22
      t121 = 6*L14
      t122 = L01*t74 + L11*t121 + L14*t116 + L14*t120
      t123 = 22*L34
      t124 = 9*L01
      t125 = 16*L34
      t126 = 12*L34
      t127 = L03*t8 + L14*t27 + L25*t24
      t128 = 18*t100 + 22*t52 + 11*t55
      t129 = L00*t108 + L01*t77 + L03*t117 + L03*t120
      dh(i, 1) = -t3
      dh(i, 2) = t6
      dh(i, 3) = -t2*(-t11*(t10 + t8 + t9) + t7)
      dh(i, 4) = -t2*(t12 + t13)
      dh(i, 5) = -t2*(L03 - t11*(t14 + t15 + t16))
      dh(i, 6) = -t2*(L03 - t11*(t14 + t17 + t18))
      dh(i, 7) = t6
      dh(i, 8) = -t20
      dh(i, 9) = -t2*(L14 - t11*(t16 + t21 + t9))
      dh(i, 10) = -t2*(t13 + t22)
      dh(i, 11) = -t2*(-t11*(t10 + t14 + t24) + t23)
      dh(i, 12) = -t2*(L14 - t11*(t18 + t25 + t9))
      dh(i, 13) = -t2*(L33 + L44 + t26)
      dh(i, 14) = -t2*(L25 - t11*(t10 + t17 + t21))
      dh(i, 15) = (2.0d0/3.0d0)*L34*k**2*pi
      dh(i, 16) = -t2*(L25 - t11*(t10 + t15 + t25))
      dh(i, 17) = -t2*(3*L25 - t11*(t14 + t27 + t9))
      dh(i, 18) = t28
      dh(i, 19) = -1.0d0/2.0d0*t20
      dh(i, 20) = -1.0d0/2.0d0*t3
      dh(i, 21) = t28
      dh(i, 22) = -t32*(t12 + t29 + t31)
      dh(i, 23) = -t2*(L03 + L14 - 1.0d0/4.0d0*k*t33)
      dh(i, 24) = -t32*(t22 + t31 + t34)
      dh(i, 25) = -t32*(t12 + t22 - t4)
      dh(i, 26) = -t2*(L03*t15 + L03*t18 + 12*t35 + 18*t36 - t45*(L44*t38 + 21 &
            *t37 + t41 + t44) + t46 + t48)
      dh(i, 27) = -t51*(L03*t47 + L13*t17 + L14*t47 + L33*t12 - t49 + t50)
      dh(i, 28) = -t51*(-t45*(L13*t57 + L25*t19 + L33*t58 + L33*t60 + L44*t56 &
            + L55*t23 + L55*t56 + 44*t35 + 84*t36 + t59 + t61 - t64*t65) + 18 &
            *t52 + t53 + t54 + 9*t55 + t69 + t75)
      dh(i, 29) = -t51*(L00*t78 + L01*t15 + L01*t25 + L03*t79 + L11*t76 + L13* &
            t68 + L14*t77 + L14*t79 + L25*t74 - t45*(L03*t83 + L04*t81 + L13* &
            t26 + L14*t57 + L33*t80 + L44*t80 + 22*t82 + 48*t84 + t85) + t86)
      dh(i, 30) = -t2*(L14*t18 + L14*t21 + L34*t87 - t45*(L33*t38 + 21*t39 + &
            t44 + t89) + t46 + 18*t88 + t90)
      dh(i, 31) = -t51*(L00*t76 + L01*t17 + L01*t21 + L03*t87 + L04*t68 + L11* &
            t78 + L14*t74 + L14*t87 + L25*t77 - t45*(L03*t57 + L04*t26 + L13* &
            t81 + L13*t91 + L14*t83 + L33*t92 + 9*t82 + 9*t84 + t85) + t86)
      dh(i, 32) = -t51*(t101 - t45*(L13*t83 + L25*t0 + L33*t97 + L44*t60 + L44 &
            *t96 + L55*t7 + L55*t97 + 18*t35 + t61 - t65*t99 + 84*t88 + t95) &
            + 18*t66 + 9*t67 + t75 + t93 + t94)
      dh(i, 33) = -t2*(L25*t15 + L25*t21 + 18*t102 - t45*(L33*t103 + t41 + 21* &
            t42 + 16*t43 + t89) + t48 + t90)
      dh(i, 34) = -t51*(t101 + t104 + t105 - t45*(L14*t0 + L25*t91 + L34*t29 + &
            L34*t34 + L44*t7 + L55*t58 + L55*t96 + 84*t102 + 22*t106 - t107* &
            t65 + t59 + t95) + t69 + 18*t70 + 2*t71 + 2*t72 + 9*t73)
      dh(i, 35) = -t2*(L00*t109 + L01*t87 + L11*t108 + L22*t108 + t119 + t122 &
            - t45*(L11*t8 + L22*t8 - k*(L14*t38 + L25*t103 - t110*t64 + t111 &
            + t112 + 120*t36) + 6*t100 + 11*t104 + t113 + t115 + 84*t52 + 8* &
            t53 + 8*t54 + 42*t55 + 22*t71 + 48*t72 + 11*t93))
      dh(i, 36) = -t51*(L00*t22 + L00*t34 + 4*L01*L14 + L01*t68 + L11*t12 + &
            L11*t29 + L22*t12 + L22*t22 - t45*(L00*t123 + L01*t26 + 44*L03* &
            L04 + L11*t123 + 44*L13*L14 + L13*t109 + L14*t114 + L22*t125 + &
            L25*t29 + L25*t34 + L33*t124 + L44*t124 - 4*k*(L03*t126 + L04*t21 &
            + L13*t15 + L14*t126 + L25*t47 - t30*t33 + t50)))
      dh(i, 37) = -t2*(L00*t121 + L01*t79 + 18*L11*L14 + L22*t121 + t119 + &
            t129 - t45*(L00*t24 + L22*t24 + L25*t108 - k*(L03*t38 + 8*t106 - &
            t110*t99 + t112 + t127 + 120*t88) + 11*t105 + t115 + t128 + 11* &
            t53 + 84*t66 + 42*t67 + 48*t71 + 22*t72 + 8*t93 + 8*t94))
      dh(i, 38) = -t2*(L00*t118 + L11*t118 + 18*L22*L25 + t122 + t129 - t45*( &
            L00*t27 + L01*t78 + L04*t29 + L11*t27 + L14*t108 - k*(L03*t103 + &
            L13*t125 + 8*L14*L33 + 120*t102 - t107*t110 + t111 + t127 + 16* &
            t35) + 8*t104 + 8*t105 + t113 + t128 + 11*t54 + 84*t70 + 16*t71 + &
            16*t72 + 42*t73 + 11*t94))
    end do
  end subroutine tilted_integrands_derivatives

end module granf_pair_integrands
