// The maths the exe needs without a C runtime, written on the x87 FPU: each function is a few
// instructions, far smaller than a polynomial. The Win32 build exports them under the C names
// (sinf, powf, ...) that GLM and the core call; the unit tests compare them with libm natively
// (x87 exists on x86-64 too).
#pragma once

float rt_sin(float x);
float rt_cos(float x);
float rt_tan(float x);
float rt_sqrt(float x);
float rt_atan2(float y, float x);
float rt_acos(float x);
float rt_asin(float x);
float rt_exp2(float x);
float rt_log2(float x);
float rt_exp(float x);
float rt_log(float x);
float rt_pow(float x, float y);
float rt_floor(float x);
float rt_ceil(float x);
float rt_fmod(float x, float y);
float rt_fabs(float x);
