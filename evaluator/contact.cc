#include "evaluator/contact.h"
