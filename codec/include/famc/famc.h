// famc/famc.h: the whole public API of the codec library in one include.
//
//   #include "famc/famc.h"
//   famc::StatusOr<famc::Animation> anim = famc::ReadAnimation("dance/");
//   famc::StatusOr<famc::EncodeResult> enc = famc::EncodeAnimation(*anim, famc::EncoderOptions{});
//   famc::StatusOr<famc::DecodedAnimation> dec = famc::Decode(enc->bytes);
//   famc::StatusOr<double> kg = famc::KarniGotsmanError(*anim, dec->animation);
//
// Every function reports errors through famc::Status / famc::StatusOr (no exceptions cross the
// API). Each header documents its own units, ownership and thread safety; examples/ has a
// complete program. See docs/DESIGN.md for the architecture and the mathematics.
#pragma once

#include "famc/animation.h"     // the data model
#include "famc/decoder.h"       // Decode, ProbeStream
#include "famc/encoder.h"       // Encoder (staged), EncodeAnimation
#include "famc/file_util.h"     // ReadFileBytes, WriteFileAtomically
#include "famc/io.h"            // ReadAnimation, WriteAnimation and friends
#include "famc/limits.h"        // Limits: the sizes readers and the decoder accept
#include "famc/metrics.h"       // KG, STED, per-vertex error maps
#include "famc/options.h"       // EncoderOptions, Improvements
#include "famc/progress.h"      // ProgressContext, CancellationToken
#include "famc/rate_control.h"  // EncodeAtTargetRate
#include "famc/rd_curve.h"      // RD curves, Pareto fronts, BD-rate
#include "famc/rd_sweep.h"      // RD sweeps over the encoder's parameters
#include "famc/status.h"        // Status, StatusOr
#include "famc/stream_parts.h"  // DecodeParts: the skinning model of a stream
