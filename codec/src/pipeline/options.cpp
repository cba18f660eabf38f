#include "famc/options.h"

#include <algorithm>
#include <sstream>
#include <vector>

namespace famc {

namespace {
struct ImprovementName {
  const char* name;
  bool Improvements::*flag;
};
constexpr ImprovementName kImprovementNames[] = {
    {"virtual-edges", &Improvements::closest_virtual_edges},
    {"neighbour-inclusion", &Improvements::neighbour_inclusion},
    {"renormalise", &Improvements::sum_to_one_weights},
    {"one-minus-w0", &Improvements::one_minus_w0},
    {"cross-product", &Improvements::cross_product},
};
}  // namespace

StatusOr<Improvements> ParseImprovements(const std::string& text) {
  if (text == "original" || text == "none" || text.empty()) return Improvements::None();
  if (text == "improved" || text == "all") return Improvements::All();
  Improvements out = Improvements::None();
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(std::remove(item.begin(), item.end(), ' '), item.end());
    if (item == "neighbor-inclusion") item = "neighbour-inclusion";
    if (item == "renormalize" || item == "sum-to-one") item = "renormalise";
    bool found = false;
    for (const auto& n : kImprovementNames) {
      if (item == n.name) {
        out.*(n.flag) = true;
        found = true;
      }
    }
    if (!found)
      return InvalidArgumentError("unknown improvement '" + item +
                                  "' (expected original, improved, or a list of virtual-edges, "
                                  "neighbour-inclusion, renormalise, one-minus-w0, cross-product)");
  }
  return out;
}

std::string ImprovementsToString(const Improvements& imp) {
  if (imp == Improvements::None()) return "original";
  if (imp == Improvements::All()) return "improved";
  std::string out;
  for (const auto& n : kImprovementNames) {
    if (imp.*(n.flag)) {
      if (!out.empty()) out += ",";
      out += n.name;
    }
  }
  return out;
}

namespace {
constexpr const char* kResidualModeNames[] = {"dct",    "temporal", "lift", "ld",
                                              "dct-ld", "lift-ld",  "auto"};
}  // namespace

StatusOr<ResidualMode> ParseResidualMode(const std::string& text) {
  if (text == "dpcm") return ResidualMode::kTemporal;
  for (int m = 0; m <= static_cast<int>(ResidualMode::kAuto); ++m)
    if (text == kResidualModeNames[m]) return static_cast<ResidualMode>(m);
  return InvalidArgumentError("unknown residual mode '" + text +
                              "' (expected dct, temporal, lift, ld, dct-ld, lift-ld or auto)");
}

const char* ResidualModeName(ResidualMode mode) {
  const int m = static_cast<int>(mode);
  return m >= 0 && m <= static_cast<int>(ResidualMode::kAuto) ? kResidualModeNames[m] : "unknown";
}

EncoderOptions EncoderOptions::Original() {
  EncoderOptions o;
  o.improvements = Improvements::None();
  return o;
}

Status EncoderOptions::Validate() const {
  auto range = [](const char* name, double v, double lo, double hi) -> Status {
    if (!(v >= lo && v <= hi))
      return InvalidArgumentError(std::string(name) + " = " + std::to_string(v) + " is outside [" +
                                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return Status::Ok();
  };
  FAMC_RETURN_IF_ERROR(range("qt", qt, 1, 24));
  FAMC_RETURN_IF_ERROR(range("qw", qw, 1, 20));
  FAMC_RETURN_IF_ERROR(range("qr", qr, 0, 24));
  FAMC_RETURN_IF_ERROR(range("key_position_bits", key_position_bits, 4, 24));
  FAMC_RETURN_IF_ERROR(range("threshold", threshold, 0, 1e6));
  FAMC_RETURN_IF_ERROR(range("target_clusters", target_clusters, 0, 1e9));
  FAMC_RETURN_IF_ERROR(range("segment_frames", segment_frames, 0, 1e9));
  FAMC_RETURN_IF_ERROR(range("dct_block", dct_block, 2, 256));
  FAMC_RETURN_IF_ERROR(range("ld_layers", ld_layers, 1, 16));
  if (static_cast<int>(residual_mode) > static_cast<int>(ResidualMode::kAuto))
    return InvalidArgumentError("residual_mode is not a known mode");
  if (static_cast<int>(ld_weights) > 1) return InvalidArgumentError("ld_weights is not known");
  return Status::Ok();
}

}  // namespace famc
