#include "evaluator/evaluate.h"
