#include "core/log.h"

void (*log_sink)(const char* text);
