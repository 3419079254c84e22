#pragma once
/// \file kernel.hpp
/// Smoothing kernels W(r, h) and their radial derivatives dW/dr, in 2D and 3D.
#include <cmath>
#include <numbers>
#include <string_view>

namespace isph {

enum class KernelType { Quintic, WendlandC2 };

/// A radially symmetric smoothing kernel with smoothing length h.
///
/// Quintic spline (Eq. 30, Morris et al. 1997), support 3h:
///   W = a_d [(3-q)^5 - 6(2-q)^5 + 15(1-q)^5], each bracket only while positive, q = r/h,
///   a_2 = 7/(478 pi h^2); a_3 = 1/(120 pi h^3).
/// The seed paper prints a_3 = 3/(358 pi h^3) (and the literature often 3/(359 pi h^3)); both are
/// misprints: 4 pi * int_0^3 q^2 w(q) dq = 120 pi exactly, which the unit test checks.
/// Wendland C2, support 2h: 2D 7/(4 pi h^2)(1-q/2)^4(2q+1), 3D 21/(16 pi h^3)(1-q/2)^4(2q+1).
class Kernel {
public:
  Kernel(KernelType type, int dim, double h) : type_(type), dim_(dim), h_(h) {
    const double pi = std::numbers::pi;
    if (type == KernelType::Quintic) {
      radius_factor_ = 3.0;
      norm_ = dim == 2 ? 7.0 / (478.0 * pi * h * h) : 1.0 / (120.0 * pi * h * h * h);
    } else {
      radius_factor_ = 2.0;
      norm_ = dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
    }
  }

  double h() const { return h_; }
  int dim() const { return dim_; }
  KernelType type() const { return type_; }
  /// Radius beyond which W = 0.
  double support() const { return radius_factor_ * h_; }

  /// W(r).
  double W(double r) const {
    const double q = r / h_;
    if (type_ == KernelType::Quintic) {
      double w = 0.0;
      if (q < 3.0) w += pow5(3.0 - q);
      if (q < 2.0) w -= 6.0 * pow5(2.0 - q);
      if (q < 1.0) w += 15.0 * pow5(1.0 - q);
      return norm_ * w;
    }
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q;
    return norm_ * a * a * a * a * (2.0 * q + 1.0);
  }

  /// dW/dr(r) divided by r: grad_i W_ij = r_ij * dW_over_r(|r_ij|). Finite at r = 0.
  double dW_over_r(double r) const {
    const double q = r / h_;
    if (type_ == KernelType::Quintic) {
      // dW/dq = -5 a [(3-q)^4 - 6(2-q)^4 + 15(1-q)^4].
      if (q >= 3.0) return 0.0;
      // For q < 1 the bracket equals q (24 - 24 q^2 + 10 q^3) exactly; dividing by q analytically
      // keeps grad W finite and smooth at r = 0.
      if (q < 1.0) return -5.0 * norm_ * (24.0 + q * q * (10.0 * q - 24.0)) / (h_ * h_);
      double d = pow4(3.0 - q);
      if (q < 2.0) d -= 6.0 * pow4(2.0 - q);
      return -5.0 * norm_ * d / (q * h_ * h_);
    }
    if (q >= 2.0) return 0.0;
    // d/dq [(1-q/2)^4 (2q+1)] = -5 q (1-q/2)^3
    const double a = 1.0 - 0.5 * q;
    return -5.0 * norm_ * a * a * a / (h_ * h_);
  }

  /// dW/dr(r).
  double dW(double r) const { return dW_over_r(r) * r; }

private:
  static double pow4(double x) { return (x * x) * (x * x); }
  static double pow5(double x) { return pow4(x) * x; }
  KernelType type_;
  int dim_;
  double h_;
  double radius_factor_ = 3.0;
  double norm_ = 0.0;
};

} // namespace isph
