#pragma once
/// \file kernel.hpp
/// Smoothing kernels W(r, h) and their radial derivatives dW/dr, in 2D and 3D.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

namespace isph {

enum class KernelType { Quintic, WendlandC2 };

/// The radius beyond which W = 0, over h: 3 for the quintic (Eq. 30), 2 for Wendland C2.
constexpr double support_over_h(KernelType type) {
  return type == KernelType::Quintic ? 3.0 : 2.0;
}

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
    radius_factor_ = support_over_h(type);
    if (type == KernelType::Quintic) {
      norm_ = dim == 2 ? 7.0 / (478.0 * pi * h * h) : 1.0 / (120.0 * pi * h * h * h);
    } else {
      norm_ = dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
    }
    inv_h_ = 1.0 / h;
    f_norm_ = -5.0 * norm_ / (h * h);
  }

  double h() const { return h_; }
  int dim() const { return dim_; }
  KernelType type() const { return type_; }
  /// Radius beyond which W = 0.
  double support() const { return radius_factor_ * h_; }

  /// W(r).
  double W(double r) const {
    double w, f;
    values(r, w, f);
    return w;
  }

  /// dW/dr(r) divided by r: grad_i W_ij = r_ij * dW_over_r(|r_ij|). Finite at r = 0.
  double dW_over_r(double r) const {
    double w, f;
    values(r, w, f);
    return f;
  }

  /// W(r) and dW/dr / r together, without a branch on r (the neighbour lists evaluate them for
  /// pairs at random distances, where the branches of the spline's pieces were mispredicted).
  void values(double r, double& w, double& f) const {
    const double q = r * inv_h_;
    if (type_ == KernelType::Quintic) {
      const double t3 = std::max(0.0, 3.0 - q), t2 = std::max(0.0, 2.0 - q),
                   t1 = std::max(0.0, 1.0 - q);
      w = norm_ * (pow5(t3) - 6.0 * pow5(t2) + 15.0 * pow5(t1));
      // dW/dq = -5 a [(3-q)^4 - 6(2-q)^4 + 15(1-q)^4]. For q < 1 the bracket equals
      // q (24 - 24 q^2 + 10 q^3) exactly; dividing by q analytically keeps grad W finite and
      // smooth at r = 0.
      const double inner = f_norm_ * (24.0 + q * q * (10.0 * q - 24.0));
      const double outer = f_norm_ * (pow4(t3) - 6.0 * pow4(t2)) / q;
      f = q < 1.0 ? inner : outer;
      return;
    }
    // Wendland C2: d/dq [(1-q/2)^4 (2q+1)] = -5 q (1-q/2)^3.
    const double a = std::max(0.0, 1.0 - 0.5 * q);
    w = norm_ * a * a * a * a * (2.0 * q + 1.0);
    f = f_norm_ * a * a * a;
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
  double inv_h_ = 0.0;
  double f_norm_ = 0.0; ///< -5 a_d / h^2: dW/dr / r = f_norm_ times the spline's own factor
};

} // namespace isph
