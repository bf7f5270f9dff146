// A value over the ground plane with its gradient and Hessian: second-order forward
// differentiation for the height functions. Sums, products and one-variable functions (the
// chain rule) carry exact first and second derivatives, so a height built from jets has an
// analytic gradient, and the slope of one layer (the gradient) can steer the next one with its
// own exact gradient (the Hessian). Plain IEEE double arithmetic in a fixed order: the same
// bits natively and in WebAssembly.
#pragma once

namespace sky {

struct Jet {
  double value = 0.0;
  double ddx = 0.0, ddz = 0.0;                // gradient
  double dxx = 0.0, dxz = 0.0, dzz = 0.0;     // Hessian (symmetric)
};

inline Jet operator+(const Jet& a, const Jet& b) {
  return {a.value + b.value, a.ddx + b.ddx, a.ddz + b.ddz, a.dxx + b.dxx, a.dxz + b.dxz, a.dzz + b.dzz};
}

inline Jet operator-(const Jet& a, const Jet& b) {
  return {a.value - b.value, a.ddx - b.ddx, a.ddz - b.ddz, a.dxx - b.dxx, a.dxz - b.dxz, a.dzz - b.dzz};
}

inline Jet operator*(double k, const Jet& a) {
  return {k * a.value, k * a.ddx, k * a.ddz, k * a.dxx, k * a.dxz, k * a.dzz};
}

inline Jet operator*(const Jet& a, const Jet& b) {
  return {a.value * b.value,
          a.value * b.ddx + b.value * a.ddx,
          a.value * b.ddz + b.value * a.ddz,
          a.value * b.dxx + b.value * a.dxx + 2.0 * a.ddx * b.ddx,
          a.value * b.dxz + b.value * a.dxz + a.ddx * b.ddz + a.ddz * b.ddx,
          a.value * b.dzz + b.value * a.dzz + 2.0 * a.ddz * b.ddz};
}

inline Jet constantJet(double v) { return {v, 0.0, 0.0, 0.0, 0.0, 0.0}; }

// f(u) from f, f' and f'' at u.value: the chain rule to second order.
inline Jet chain(const Jet& u, double f, double f1, double f2) {
  return {f,
          f1 * u.ddx,
          f1 * u.ddz,
          f1 * u.dxx + f2 * u.ddx * u.ddx,
          f1 * u.dxz + f2 * u.ddx * u.ddz,
          f1 * u.dzz + f2 * u.ddz * u.ddz};
}

}  // namespace sky
