// Diagnostics from the core reach a person through a sink the platform sets (stderr in the
// runner, OutputDebugString/none in the exe). The core itself never prints.
#pragma once
#include "config.h"

extern void (*log_sink)(const char* text);

inline void log_text(const char* text)
{
#if INTRO_LOG
    if (log_sink) log_sink(text);
#else
    (void)text;
#endif
}
