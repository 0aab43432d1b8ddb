#include "pqh/objects.h"

#include <cmath>
#include <numbers>

namespace pqh {

std::uint64_t Random::next() {
  // SplitMix64 (Steele, Lea & Flood 2014): full period, passes BigCrush, trivially seedable.
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double Random::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Random::uniform(double low, double high) { return low + (high - low) * uniform(); }

double Random::normal() {
  const double u1 = 1.0 - uniform();  // in (0, 1], so the log is finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

bool parse_object(std::string_view name, Object& object) {
  if (name == "bar") object = Object::bar;
  else if (name == "box") object = Object::box;
  else if (name == "cylinder") object = Object::cylinder;
  else if (name == "sphere") object = Object::sphere;
  else return false;
  return true;
}

namespace {

// A contact uniform by area on the surface of an axis-aligned box of half-extents h.
Contact on_box(const Eigen::Vector3d& h, Random& random) {
  const double areas[3] = {h.y() * h.z(), h.x() * h.z(), h.x() * h.y()};  // faces normal to x, y, z
  const double pick = random.uniform() * 2.0 * (areas[0] + areas[1] + areas[2]);
  double acc = 0.0;
  int face = 5;
  for (int f = 0; f < 6; ++f) {
    acc += areas[f / 2];
    if (pick < acc) {
      face = f;
      break;
    }
  }
  const int axis = face / 2;
  const double side = (face % 2 == 0) ? 1.0 : -1.0;
  Contact c;
  for (int i = 0; i < 3; ++i) c.position[i] = random.uniform(-h[i], h[i]);
  c.position[axis] = side * h[axis];
  c.normal = Eigen::Vector3d::Zero();
  c.normal[axis] = -side;  // inward
  return c;
}

Contact on_cylinder(double radius, double half_height, Random& random) {
  const double side_area = 2.0 * std::numbers::pi * radius * 2.0 * half_height;
  const double cap_area = std::numbers::pi * radius * radius;
  const double pick = random.uniform() * (side_area + 2.0 * cap_area);
  Contact c;
  if (pick < side_area) {
    const double phi = random.uniform(0.0, 2.0 * std::numbers::pi);
    c.position = {radius * std::cos(phi), radius * std::sin(phi), random.uniform(-half_height, half_height)};
    c.normal = {-std::cos(phi), -std::sin(phi), 0.0};
  } else {
    const double side = pick < side_area + cap_area ? 1.0 : -1.0;
    const double r = radius * std::sqrt(random.uniform());  // uniform on the disc
    const double phi = random.uniform(0.0, 2.0 * std::numbers::pi);
    c.position = {r * std::cos(phi), r * std::sin(phi), side * half_height};
    c.normal = {0.0, 0.0, -side};
  }
  return c;
}

Contact on_sphere(double radius, Random& random) {
  Eigen::Vector3d u;
  do {
    u = {random.normal(), random.normal(), random.normal()};
  } while (u.norm() < 1e-12);
  u.normalize();
  Contact c;
  c.position = radius * u;
  c.normal = -u;
  return c;
}

}  // namespace

Grasp sample_grasp(Object object, int contacts, int edges, double friction, std::uint64_t seed,
                   WrenchSet wrench_set) {
  Random random(seed);
  Grasp grasp;
  grasp.edges = edges;
  grasp.friction = friction;
  grasp.wrench_set = wrench_set;
  for (int i = 0; i < contacts; ++i) {
    switch (object) {
      case Object::bar: grasp.contacts.push_back(on_box({0.5, 0.05, 0.05}, random)); break;
      case Object::box: grasp.contacts.push_back(on_box({0.15, 0.1, 0.05}, random)); break;
      case Object::cylinder: grasp.contacts.push_back(on_cylinder(0.05, 0.1, random)); break;
      case Object::sphere: grasp.contacts.push_back(on_sphere(0.1, random)); break;
    }
  }
  return grasp;
}

}  // namespace pqh
