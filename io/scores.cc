#include "io/scores.h"

#include <type_traits>

namespace grasp::io {

database::GraspScores ScoresOf(const evaluator::EvalResult& r) {
  database::GraspScores s;
  s.status = evaluator::ToString(r.status);
  s.force_closure = r.force_closure;
  s.min_radius_exact = r.min_radius_exact;
  s.min_radius = r.min_radius;
  s.volume = r.volume;
  s.epsilon = r.epsilon;
  s.gws_volume = r.gws_volume;
  s.num_hyperplanes = r.num_hyperplanes;
  s.closed = r.closed;
  s.offset_resistible = r.offset_resistible;
  return s;
}

Json ScoresToJson(const database::GraspScores& scores) {
  Json out = Json::object();
  scores.ForEach([&](const char* name, const auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) {
      out[name] = Number(value);
    } else {
      out[name] = value;
    }
  });
  return out;
}

}  // namespace grasp::io
