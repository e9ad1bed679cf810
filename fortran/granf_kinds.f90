!> Kinds and constants shared by every granf kernel module.
module granf_kinds
  use, intrinsic :: iso_fortran_env, only: int32, int64, real64
  implicit none
  private
  public :: dp, i4, i8, pi

  integer, parameter :: dp = real64
  integer, parameter :: i4 = int32
  integer, parameter :: i8 = int64
  real(dp), parameter :: pi = 3.14159265358979323846264338327950288_dp
end module granf_kinds
