#pragma once
// The bridge from the particle table to the output layer: every field the
// table declares as output becomes a named array of a Frame.
#include "output/frame.hpp"
#include "physics/particles.hpp"

namespace sph::driver {

template <int Dim>
output::Frame frame_of(const physics::Particles<Dim>& p, double time, long step) {
  output::Frame f;
  f.time = time;
  f.step = step;
  f.n = p.real();
  f.dim = Dim;
  f.positions = p.x.empty() ? nullptr : p.x[0].data();
  p.for_each_field([&f](const physics::FieldInfo& info, const auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    if (!info.output) return;
    if constexpr (std::is_same_v<T, double>) {
      output::RealField r;
      r.name = info.name;
      r.components = 1;
      r.data = field.data();
      f.real_fields.push_back(r);
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      f.int_fields.push_back(output::IntField{info.name, field.data()});
    } else {
      output::RealField r;
      r.name = info.name;
      r.components = Dim;
      r.data = field.empty() ? nullptr : field[0].data();
      r.vector = true;
      f.real_fields.push_back(r);
    }
  });
  return f;
}

}  // namespace sph::driver
