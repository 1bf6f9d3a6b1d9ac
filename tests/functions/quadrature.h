#pragma once
// Composite Simpson quadrature of f over [a, b] with n (even) intervals: the reference the
// joint-function tests compare closed-form integrals against.
namespace gaitforge::test_support {

template <class F>
double simpson(const F& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * f(a + i * h);
  return sum * h / 3;
}

}  // namespace gaitforge::test_support
