#include "evaluator/exact_scores.h"
