// Test-only plant for the substitute backstepping law: the skidding vehicle (1), (4) restricted to
// vy + d0 omega = 0 (the design model), written out here independently of the firmware, with the
// true friction (5)-(7), an analytic ellipse reference for z and an independent Lyapunov function.
#pragma once

#include <cmath>

#include "control/backstepping_controller.hpp"

namespace bs_test {

using Xc = skid::control::ControllerStateVector<double>;
using State6 = skid::model::StateVector<double>;

// ATRV-2 values of section 4.
constexpr double kM = 116.0, kJ = 20.0, kD0 = 0.18, kA = 0.37, kB = 0.55, kTau = 0.315, kG = 9.81;
constexpr double kMz = kJ + kM * kD0 * kD0;  // yaw inertia about z

struct TrueFriction {
  double fr = 0.1, mu = 0.9, beta = 100.0;
};

// Reduced state q = (X, Y, th, vx, omega, fr_hat, mu_hat).
struct Q {
  double X, Y, th, vx, w, fr_hat, mu_hat;
};

inline Q operator+(const Q& a, const Q& b) {
  return {a.X + b.X, a.Y + b.Y, a.th + b.th, a.vx + b.vx, a.w + b.w, a.fr_hat + b.fr_hat, a.mu_hat + b.mu_hat};
}
inline Q operator*(double s, const Q& a) { return {s * a.X, s * a.Y, s * a.th, s * a.vx, s * a.w, s * a.fr_hat, s * a.mu_hat}; }

inline State6 full_state(const Q& q) {
  State6 x;
  x << q.X, q.Y, q.th, q.vx, -kD0 * q.w, q.w;
  return x;
}

// Ellipse z_r(t) = (rx cos(W t), ry sin(W t)), counter-clockwise: v_r > 0, curvature and speed vary.
struct Ellipse {
  double rx = 3.0, ry = 2.0, W = 0.3;

  skid::trajectory::ReferenceSample<double> sample(double t) const {
    const double c = std::cos(W * t), s = std::sin(W * t);
    const double x1 = -rx * W * s, y1 = ry * W * c;
    const double x2 = -rx * W * W * c, y2 = -ry * W * W * s;
    const double x3 = rx * W * W * W * s, y3 = -ry * W * W * W * c;
    const double N = x1 * y2 - y1 * x2, D = x1 * x1 + y1 * y1;
    const double N1 = x1 * y3 - y1 * x3, D1 = 2.0 * (x1 * x2 + y1 * y2);
    skid::trajectory::ReferenceSample<double> r;
    r.p << rx * c, ry * s, std::atan2(y1, x1);  // th_r = atan2(Y_zr', X_zr') as in section 4
    r.dp << x1, y1, N / D;
    r.ddp << x2, y2, (N1 * D - N * D1) / (D * D);
    r.dddz << x3, y3;
    return r;
  }
};

// True dissipative terms on the constraint, eqs. (3), (5)-(7) written out.
struct Dissipation {
  double Rx, Fy, Mr;
};

inline Dissipation dissipation(const TrueFriction& f, double vx, double w) {
  const double vy = -kD0 * w;
  const double mg = kM * kG;
  const double tx1 = std::tanh(f.beta * (vx - kTau * w)), tx2 = std::tanh(f.beta * (vx + kTau * w));
  const double ty1 = std::tanh(f.beta * (vy + kA * w)), ty3 = std::tanh(f.beta * (vy - kB * w));
  return {f.fr * mg / 2.0 * (tx1 + tx2), f.mu * mg / (kA + kB) * (kB * ty1 + kA * ty3),
          f.mu * kA * kB * mg / (kA + kB) * (ty1 - ty3) + f.fr * kTau * mg / 2.0 * (tx2 - tx1)};
}

// Closed-loop derivative: constrained model driven by the controller at time t.
inline Q closed_loop_rate(const skid::control::BacksteppingController<double>& ctl, const Ellipse& ref,
                          const TrueFriction& f, double t, const Q& q) {
  Xc xc = Xc::Zero();
  xc[0] = q.fr_hat;
  xc[1] = q.mu_hat;
  Xc xc_dot = Xc::Zero();
  const auto out = ctl.evaluate(ref.sample(t), full_state(q), xc, &xc_dot);
  const Dissipation d = dissipation(f, q.vx, q.w);
  const double c = std::cos(q.th), s = std::sin(q.th);
  // X_dot, Y_dot from (1) with vy = -d0 omega; reduced dynamics with the constraint force eliminated.
  return {c * q.vx + s * kD0 * q.w,
          s * q.vx - c * kD0 * q.w,
          q.w,
          (out.u[0] - kM * kD0 * q.w * q.w - d.Rx) / kM,
          (out.u[1] + kM * kD0 * q.vx * q.w - d.Mr + kD0 * d.Fy) / kMz,
          xc_dot[0],
          xc_dot[1]};
}

inline Q rk4_step(const skid::control::BacksteppingController<double>& ctl, const Ellipse& ref,
                  const TrueFriction& f, double t, const Q& q, double h) {
  const Q k1 = closed_loop_rate(ctl, ref, f, t, q);
  const Q k2 = closed_loop_rate(ctl, ref, f, t + h / 2, q + (h / 2) * k1);
  const Q k3 = closed_loop_rate(ctl, ref, f, t + h / 2, q + (h / 2) * k2);
  const Q k4 = closed_loop_rate(ctl, ref, f, t + h, q + h * k3);
  return q + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// The Lyapunov function of the design, computed from its definition with the TRUE coefficients,
// and its dissipation W = -V_dot (without projection).
struct Lyap {
  double ex, ey, eth, v_c, w_c, ev, ew, V, W;
};

inline Lyap lyapunov(const skid::control::BacksteppingGains<double>& g, const Ellipse& ref, const TrueFriction& f,
                     double t, const Q& q) {
  const auto r = ref.sample(t);
  const double zx = q.X + kD0 * std::cos(q.th), zy = q.Y + kD0 * std::sin(q.th);
  const double dX = r.p[0] - zx, dY = r.p[1] - zy;
  Lyap l;
  l.ex = std::cos(q.th) * dX + std::sin(q.th) * dY;
  l.ey = -std::sin(q.th) * dX + std::cos(q.th) * dY;
  l.eth = r.p[2] - q.th;
  const double v_r = std::hypot(r.dp[0], r.dp[1]);  // |z_r'|: the reference is a forward unicycle motion
  l.v_c = v_r * std::cos(l.eth) + g.k1 * l.ex;
  l.w_c = r.dp[2] + v_r * (g.k2 * l.ey + g.k3 * std::sin(l.eth));
  l.ev = q.vx - l.v_c;
  l.ew = q.w - l.w_c;
  l.V = 0.5 * (l.ex * l.ex + l.ey * l.ey) + (1.0 - std::cos(l.eth)) / g.k2 + 0.5 * l.ev * l.ev + 0.5 * l.ew * l.ew;
  if (g.k5 > 0) l.V += (q.fr_hat - f.fr) * (q.fr_hat - f.fr) / (2.0 * g.k5);
  if (g.k7 > 0) l.V += (q.mu_hat - f.mu) * (q.mu_hat - f.mu) / (2.0 * g.k7);
  const double se = std::sin(l.eth);
  l.W = g.k1 * l.ex * l.ex + g.k3 / g.k2 * v_r * se * se + g.k4 * l.ev * l.ev + g.k6 * l.ew * l.ew;
  return l;
}

inline double tracking_error_norm(const Lyap& l) {
  return std::sqrt(l.ex * l.ex + l.ey * l.ey + std::sin(l.eth) * std::sin(l.eth));
}

}  // namespace bs_test
