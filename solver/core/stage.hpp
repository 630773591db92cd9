// A stage is one piece of physics run once per step in a fixed phase order. The
// registry creates only the stages a scene declares.
#pragma once
#include <string>

namespace hydem {

struct World;

enum class Phase { neighbor = 0, force = 1, post_force = 2, integrate = 3, cell = 4 };

const char* phase_name(Phase p);

class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::string name() const = 0;
  virtual Phase phase() const = 0;
  // Called once after the world is assembled (and again after a resume).
  virtual void setup(World&) {}
  virtual void run(World& w) = 0;
};

}  // namespace hydem
