#include "evaluator/wrench_hull.h"
