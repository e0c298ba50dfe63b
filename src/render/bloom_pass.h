// Bloom (issue 13): the HDR target filtered down a chain of BLOOM_LEVELS levels (a quarter of
// its size, then halving) and
// back up (shaders/bloom.frag, a dual Kawase filter), each level going up mixed with the one
// going down at its size, so that the glow is a sum of ever wider blurs whose weights sum to
// one. The post pass mixes FrameTargets::bloom_up[0] into the radiance with BLOOM_STRENGTH
// before the tone curve: the bright lamps and highlights glow, and no energy is added.
#pragma once
#include "render/frame_inputs.h"
#include "render/frame_targets.h"
#include "render/world.h"

bool bloom_pass_init();
void bloom_pass(const World& world, const FrameInputs& frame, FrameTargets& targets);
// The weight of the coarser level in each step up: the glow's tail (the share of its energy
// beyond the finest level is BLOOM_TAIL).
const float BLOOM_TAIL = 0.6f;
