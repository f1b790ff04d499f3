#include "gnc/entry/planet_model.hpp"

namespace gnc::entry {

namespace {
constexpr const char* kNonRotating = "non_rotating";
constexpr const char* kOtherModels[] = {"rotating", "rotating_j2", "j2"};
}  // namespace

const char* planet_model_name(const models::Planet& planet) {
  if (planet.rotation) return planet.j2_on ? "rotating_j2" : "rotating";
  return planet.j2_on ? "j2" : kNonRotating;
}

std::string problem_suffix(const models::Planet& planet) {
  const std::string name = planet_model_name(planet);
  return name == kNonRotating ? std::string() : "/" + name;
}

const char* problem_planet_model(const std::string& problem) {
  for (const char* name : kOtherModels) {
    const std::string suffix = std::string("/") + name;
    if (problem.size() > suffix.size() && problem.compare(problem.size() - suffix.size(), suffix.size(), suffix) == 0)
      return name;
  }
  return kNonRotating;
}

}  // namespace gnc::entry
