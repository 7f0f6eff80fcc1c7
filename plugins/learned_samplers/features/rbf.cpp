// rbf: Gaussian radial basis functions on a k^dim grid over the bounds, so that the
// sampler can learn any smooth shape over them.
#include <cmath>

#include "features/feature.h"

namespace refinery::learned {

namespace {

/// Centre c_i of cell i of a k-per-axis grid (cell centres), width sigma = `width` times
/// the cell size per axis; value exp(-½ Σ_a ((x_a - c_ia) / sigma_a)²) in (0, 1]. Centres
/// are ordered with the first axis varying fastest.
class Rbf final : public Feature {
 public:
  Rbf(int k, double width) : k_(k), width_(width) {}
  int size(int dimension) const override {
    int n = 1;
    for (int a = 0; a < dimension; ++a) n *= k_;
    return n;
  }
  bool sizeDependsOnDimension() const override { return true; }
  void evaluate(const FeatureContext& context, const FeaturePoint& point,
                double* out) const override {
    const Bounds& b = context.sample->bounds;
    const int dim = context.dimension;
    // Per axis, the k one-dimensional factors; the basis functions are their products.
    Eigen::MatrixXd factor(k_, dim);
    for (int a = 0; a < dim; ++a) {
      const double cell = (b.upper[a] - b.lower[a]) / k_;
      const double sigma = width_ * cell;
      for (int i = 0; i < k_; ++i) {
        if (sigma <= 0.0) {
          factor(i, a) = 1.0;
          continue;
        }
        const double z = ((*point.x)[a] - (b.lower[a] + (i + 0.5) * cell)) / sigma;
        factor(i, a) = std::exp(-0.5 * z * z);
      }
    }
    const int n = size(dim);
    for (int j = 0; j < n; ++j) {
      double value = 1.0;
      int rest = j;
      for (int a = 0; a < dim; ++a) {
        value *= factor(rest % k_, a);
        rest /= k_;
      }
      out[j] = value;
    }
  }

 private:
  int k_;
  double width_;
};

}  // namespace

std::unique_ptr<Feature> makeRbf(ConfigReader& settings) {
  const int k = static_cast<int>(settings.getInt("k", 3, 1, 10));
  return std::make_unique<Rbf>(k, settings.getPositive("width", 1.0));
}

}  // namespace refinery::learned
