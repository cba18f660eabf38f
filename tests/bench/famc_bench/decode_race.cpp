#include "decode_race.h"

#include <algorithm>
#include <fstream>

#include "famc/decoder.h"
#include "famc/encoder.h"

namespace famc::bench {

const BenchPoint* FirstPointReachingKg(const std::vector<BenchPoint>& front, double kg) {
  for (const BenchPoint& p : front)
    if (p.kg <= kg) return &p;
  return front.empty() ? nullptr : &front.back();
}

double LoadAverage() {
  std::ifstream file("/proc/loadavg");
  double load = -1;
  if (!(file >> load)) return -1;
  return load;
}

StatusOr<DecodeRace> RaceDecoders(const Animation& animation, const BenchPoint& famc_point,
                                  const BenchPoint& draco_point, DracoMethod method, int rounds) {
  DecodeRace race;
  race.sequence = animation.name;
  race.famc_setting = famc_point.setting;
  race.draco_codec = draco_point.codec;
  race.draco_setting = draco_point.setting;
  race.vertices = animation.vertex_count;
  race.frames = animation.frame_count;
  race.rounds = std::max(1, rounds);

  Encoder encoder(std::make_shared<const Animation>(animation));
  auto famc_encoded = encoder.Encode(famc_point.famc_options);
  if (!famc_encoded.ok()) return famc_encoded.status().WithContext("race: famc encode");
  const std::vector<uint8_t> famc_bytes = std::move(famc_encoded->bytes);
  DracoPointMap map;
  if (method == DracoMethod::kEdgebreaker) {
    auto learnt = LearnDracoPointMap(animation);
    if (!learnt.ok()) return learnt.status().WithContext("race: draco point map");
    map = std::move(learnt).value();
  }
  auto draco_frames = EncodeDracoFrames(animation, method, draco_point.bits);
  if (!draco_frames.ok()) return draco_frames.status().WithContext("race: draco encode");

  race.load_before = LoadAverage();
  race.famc_seconds = race.draco_seconds = 1e300;
  std::vector<float> draco_positions;
  for (int round = 0; round < race.rounds; ++round) {
    Stopwatch famc_watch;
    auto decoded = Decode(famc_bytes);
    race.famc_seconds = std::min(race.famc_seconds, famc_watch.Seconds());
    if (!decoded.ok()) return decoded.status().WithContext("race: famc decode");

    Stopwatch draco_watch;
    FAMC_RETURN_IF_ERROR(DecodeDracoFrames(*draco_frames, animation.vertex_count,
                                           method == DracoMethod::kEdgebreaker ? &map : nullptr,
                                           draco_positions)
                             .WithContext("race: draco decode"));
    race.draco_seconds = std::min(race.draco_seconds, draco_watch.Seconds());
  }
  race.load_after = LoadAverage();
  return race;
}

}  // namespace famc::bench
