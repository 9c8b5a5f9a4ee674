#include "evaluator/surface.h"
