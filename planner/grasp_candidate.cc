#include "planner/grasp_candidate.h"

namespace grasp::planner {

const char* ToString(Rejection rejection) {
  static const char* const kNames[kNumRejections] = {"no_opposite_surface",
                                                     "too_wide",
                                                     "not_antipodal",
                                                     "not_promising",
                                                     "pad_inside",
                                                     "too_few_contacts",
                                                     "squeeze_not_held",
                                                     "collision_grasp",
                                                     "collision_approach",
                                                     "collision_obstacle",
                                                     "table",
                                                     "not_force_closure",
                                                     "offset_not_resistible",
                                                     "evaluation_failed"};
  const int i = static_cast<int>(rejection);
  return i >= 0 && i < kNumRejections ? kNames[i] : "unknown";
}

}  // namespace grasp::planner
