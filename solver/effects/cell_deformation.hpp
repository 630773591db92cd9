// Homogeneous deformation of the periodic cell and of space with it: F = exp(L dt),
// H <- F H, x <- F x. The fluctuating velocities are not changed, so an affine-only
// motion creates no fluctuating velocity. The initial L is applied at setup unless the
// run resumes from its own checkpoint.
#pragma once
#include "core/stage.hpp"
#include "core/types.hpp"

namespace hydem {

// A particle stage: prepare() advances the cell (and clump centres) and forms F; each
// particle's x <- F x is its per-particle part.
class CellDeformation final : public ParticleStage {
 public:
  explicit CellDeformation(const Mat3& initial_L, bool set_L) : L0_(initial_L), set_L_(set_L) {}
  std::string name() const override { return "cell_deformation"; }
  Phase phase() const override { return Phase::cell; }
  void setup(World& w) override;
  void prepare(World& w) override;
  void run_particles(World& w, std::size_t begin, std::size_t end) override;

 private:
  Mat3 L0_;
  Mat3 F_ = Mat3::Identity();  // this step's exp(L dt), formed in prepare()
  bool set_L_;
};

}  // namespace hydem
