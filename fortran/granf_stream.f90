!> Free streaming in the local Lagrangian frame (Sec. IV): the inertial force
!> -m a.V turns V into V - a.V dt, a_kl = a delta_kx delta_ly; and the
!> thermostat that keeps the homogeneous cooling state at fixed T.
module granf_stream
  use granf_kinds, only: dp
  implicit none
  private
  public :: shear_stream, rescale_peculiar

contains

  pure subroutine shear_stream(v, shear_dt)
    real(dp), intent(inout), contiguous :: v(:, :)
    real(dp), intent(in) :: shear_dt      ! a dt
    v(1, :) = v(1, :) - shear_dt * v(2, :)
  end subroutine shear_stream

  !> Thermostat of the homogeneous cooling state: remove the mixture's mean
  !> velocity and scale the peculiar velocities to kinetic energy `target`.
  !> Collisions conserve the mean velocity but the scaling would amplify its
  !> round-off by sqrt(E0/E) every step (a growth exp(zeta t / 2)); removing
  !> it keeps the total momentum at round-off level for any run length.
  !> One pass gathers the momentum and the energies, one pass rescales; the
  !> species' kinetic energies after the rescaling come out in `e_species`,
  !> so a temperature sample costs no further pass.
  pure subroutine rescale_peculiar(v, n1, mass, target, e_species)
    real(dp), intent(inout), contiguous :: v(:, :)
    integer, intent(in) :: n1
    real(dp), intent(in) :: mass(2), target
    real(dp), intent(out) :: e_species(2)
    real(dp) :: p(3, 2), s2(2), u(3), total_mass, e, factor, nm(2)
    integer :: k, n
    n = size(v, 2)
    p = 0.0_dp
    s2 = 0.0_dp
    do k = 1, n1
      p(:, 1) = p(:, 1) + v(:, k)
      s2(1) = s2(1) + v(1, k) * v(1, k) + v(2, k) * v(2, k) + v(3, k) * v(3, k)
    end do
    do k = n1 + 1, n
      p(:, 2) = p(:, 2) + v(:, k)
      s2(2) = s2(2) + v(1, k) * v(1, k) + v(2, k) * v(2, k) + v(3, k) * v(3, k)
    end do
    nm = [mass(1) * n1, mass(2) * (n - n1)]
    total_mass = nm(1) + nm(2)
    u = (mass(1) * p(:, 1) + mass(2) * p(:, 2)) / total_mass
    ! sum_k m/2 (v_k - u)^2 per species, from the sums: no second reading pass
    e_species(1) = 0.5_dp * mass(1) * (s2(1) - 2.0_dp * dot_product(u, p(:, 1))) + 0.5_dp * nm(1) * dot_product(u, u)
    e_species(2) = 0.5_dp * mass(2) * (s2(2) - 2.0_dp * dot_product(u, p(:, 2))) + 0.5_dp * nm(2) * dot_product(u, u)
    e = e_species(1) + e_species(2)
    factor = 1.0_dp
    if (e > 0.0_dp) factor = sqrt(target / e)
    do k = 1, n
      v(:, k) = factor * (v(:, k) - u)
    end do
    e_species = factor * factor * e_species
  end subroutine rescale_peculiar

end module granf_stream
