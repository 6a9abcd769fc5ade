#include "core/plan/eipm_stage.h"

#include <algorithm>
#include <cmath>

namespace gaitapp {

void stumpff(double z, double c[5]) {
  // Power series where the closed forms would cancel: c_n = sum z^j / (2j+n)!.
  if (std::fabs(z) < 4.0) {
    double factorial = 1.0;  // n!
    for (int n = 0; n < 5; ++n) {
      if (n > 0) factorial *= n;
      double term = 1.0 / factorial;
      double sum = term;
      for (int j = 0; j < 40; ++j) {
        term *= z / ((2.0 * j + n + 1.0) * (2.0 * j + n + 2.0));
        sum += term;
        if (std::fabs(term) < 1e-18 * std::fabs(sum)) break;
      }
      c[n] = sum;
    }
    return;
  }
  // Closed forms for c0, c1, then the recurrence z c_{n+2} = c_n - 1/n!.
  if (z > 0) {
    const double r = std::sqrt(z);
    c[0] = std::cosh(r);
    c[1] = std::sinh(r) / r;
  } else {
    const double r = std::sqrt(-z);
    c[0] = std::cos(r);
    c[1] = std::sin(r) / r;
  }
  c[2] = (c[0] - 1.0) / z;
  c[3] = (c[1] - 1.0) / z;
  c[4] = (c[2] - 0.5) / z;
}

StageEval evalStage(const EipmStage& s, double tau) {
  double c[5];
  stumpff(s.k * tau * tau, c);
  // Generalised cosh C, sinh S and their repeated integrals Cm = int S, Sm = int Cm, Qm = int Sm.
  const double t2 = tau * tau;
  const double C = c[0], S = tau * c[1], Cm = t2 * c[2], Sm = t2 * tau * c[3], Qm = t2 * t2 * c[4];
  StageEval e;
  e.x = s.x0 + s.v0 * S + s.a0 * Cm;
  e.v = s.v0 * C + s.a0 * S;
  e.a = s.a0 * C + s.k * s.v0 * S;
  e.X = s.x0 * tau + s.v0 * Cm + s.a0 * Sm;
  e.XX = 0.5 * s.x0 * t2 + s.v0 * Sm + s.a0 * Qm;
  return e;
}

double stageTimeToReach(double k, double dx, double v0, double v1) {
  // dx = h (v0 + v1) with h = tanh(w T / 2) / w (tan for k < 0, T / 2 for k = 0).
  const double h = dx / (v0 + v1);
  const double z = k * h * h;
  if (!(z < 1.0)) return -1.0;
  double A;
  if (std::fabs(z) < 0.1) {
    // atanh(sqrt z)/sqrt z = sum z^j / (2j + 1), valid for both signs of z.
    A = 0.0;
    double zj = 1.0;
    for (int j = 0; j < 30; ++j) {
      A += zj / (2.0 * j + 1.0);
      zj *= z;
    }
  } else if (z > 0) {
    A = std::atanh(std::sqrt(z)) / std::sqrt(z);
  } else {
    A = std::atan(std::sqrt(-z)) / std::sqrt(-z);
  }
  return 2.0 * h * A;
}

double stageMinSquaredVelocity(double dx, double v0sq, double a0, double a1) {
  // v^2(s) = v0^2 + 2 (a0 s + (a1 - a0) s^2 / (2 dx)), s in [0, dx]: the ends, and the
  // interior minimum v0^2 - a0^2 dx / (a1 - a0) where a changes sign from - to +.
  double lo = std::min(v0sq, v0sq + dx * (a0 + a1));
  if (dx > 0.0 && a0 < 0.0 && a1 > 0.0) lo = std::min(lo, v0sq - a0 * a0 * dx / (a1 - a0));
  return lo;
}

double stageMoment(const EipmStage& s, const StageEval& e, double mass, double gravity,
                   double height) {
  return s.sigma * mass * (gravity * (e.x - stageZmp(s, e.x)) - height * e.a);
}

double stageAngularMomentum(const EipmStage& s, const StageEval& e, double tau, double mass,
                            double gravity, double height) {
  // int (x - zmp) = (1 - slope) X - offset tau; int x'' = v - v0.
  const double gx = gravity * ((1.0 - s.zmpSlope) * e.X - s.zmpOffset * tau);
  return s.L0 + s.sigma * mass * (gx - height * (e.v - s.v0));
}

double stageAngularMomentumIntegral(const EipmStage& s, const StageEval& e, double tau,
                                    double mass, double gravity, double height) {
  // int int (x - zmp) = (1 - slope) XX - offset tau^2 / 2; int (v - v0) = x - x0 - v0 tau.
  const double gx = gravity * ((1.0 - s.zmpSlope) * e.XX - 0.5 * s.zmpOffset * tau * tau);
  return s.L0 * tau + s.sigma * mass * (gx - height * (e.x - s.x0 - s.v0 * tau));
}

}  // namespace gaitapp
