#include "evaluator/disturbance.h"
