#include "cueing/filter_cascade.hpp"

namespace aw::cueing {

FilterCascade make_cascade(std::vector<FilterCoefficients> stages) {
  FilterCascade out;
  out.stages.reserve(stages.size());
  for (FilterCoefficients& s : stages) out.stages.push_back(normalised(std::move(s)));
  return out;
}

FilterCascade in_series(const FilterCascade& a, const FilterCascade& b) {
  FilterCascade out = a;
  out.stages.insert(out.stages.end(), b.stages.begin(), b.stages.end());
  return out;
}

CascadeMemory make_memory(const FilterCascade& cascade) {
  CascadeMemory m;
  m.stages.reserve(cascade.stages.size());
  for (const FilterCoefficients& s : cascade.stages) m.stages.push_back(make_memory(s));
  return m;
}

double cascade_step(const FilterCascade& cascade, CascadeMemory& memory, double input) {
  double x = input;
  for (std::size_t i = 0; i < cascade.stages.size(); ++i) {
    x = filter_step(cascade.stages[i], memory.stages[i], x);
  }
  return x;
}

void set_steady_state(const FilterCascade& cascade, CascadeMemory& memory, double x) {
  for (std::size_t i = 0; i < cascade.stages.size(); ++i) {
    set_steady_state(cascade.stages[i], memory.stages[i], x);
    x = memory.stages[i].y;
  }
}

double dc_gain(const FilterCascade& cascade) {
  double g = 1.0;
  for (const FilterCoefficients& s : cascade.stages) g *= dc_gain(s);
  return g;
}

std::complex<double> frequency_response(const FilterCascade& cascade, double w_radps,
                                        double sample_period_s) {
  std::complex<double> h = 1.0;
  for (const FilterCoefficients& s : cascade.stages) {
    h *= frequency_response(s, w_radps, sample_period_s);
  }
  return h;
}

bool is_stable(const FilterCascade& cascade) {
  for (const FilterCoefficients& s : cascade.stages) {
    if (!is_stable(s)) return false;
  }
  return true;
}

int zeros_at_dc(const FilterCascade& cascade) {
  int n = 0;
  for (const FilterCoefficients& s : cascade.stages) n += zeros_at_dc(s);
  return n;
}

namespace {
std::vector<double> multiply(const std::vector<double>& p, const std::vector<double>& q) {
  std::vector<double> r(p.size() + q.size() - 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  }
  return r;
}
}  // namespace

FilterCoefficients combined(const FilterCascade& cascade) {
  FilterCoefficients out{{1.0}, {1.0}};
  for (const FilterCoefficients& s : cascade.stages) {
    out.b = multiply(out.b, s.b);
    out.a = multiply(out.a, s.a);
  }
  return out;
}

}  // namespace aw::cueing
