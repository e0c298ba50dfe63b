// intro::stats() bookkeeping: where the counts are taken (uploads, compiles, init). The compo
// exe never reads them, so it does not keep them (INTRO_STATS, src/config.h).
#pragma once
#include "config.h"
#include "core/intro.h"

#if INTRO_STATS
#define STAT(statement) statement
extern intro::Stats intro_stats;
#else
#define STAT(statement)
#endif
