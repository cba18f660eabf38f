#include "cli_options.h"

#include "famc/file_util.h"

namespace famc::cli {

namespace {

constexpr const char* kGroup = "Encoder options (docs/options.md)";
constexpr int64_t kMaxParamsFileBytes = int64_t{16} << 20;

const char* JsonTypeName(const nlohmann::json& value) {
  return value.is_null() ? "null" : value.is_array() ? "an array" : "an object";
}

}  // namespace

void EncoderFlags::Add(CLI::App* app) {
  app->add_option("--params", params_file_,
                  "take the options from FILE.json: a `famc encode --json` output or an inspector "
                  "sidecar (their \"params\" object) or an options object; flags override it")
      ->type_name("FILE")
      ->group(kGroup);
  for (const OptionShorthand& s : OptionShorthands())
    parsed_[s.flag] = app->add_option(std::string("--") + s.flag, texts_[s.flag], s.help)
                          ->type_name(s.value_name)
                          ->group(kGroup);
  for (const OptionSpec& spec : OptionTable())
    parsed_[spec.flag] =
        app->add_option(std::string("--") + spec.flag, texts_[spec.flag], OptionHelpText(spec))
            ->type_name(OptionValueName(spec.kind))
            ->group(kGroup);
}

bool EncoderFlags::Given(std::string_view flag) const {
  const auto it = parsed_.find(flag);
  return it != parsed_.end() && it->second->count() > 0;
}

Status EncoderFlags::Resolve() {
  options = EncoderOptions{};
  if (!params_file_.empty()) {
    FAMC_ASSIGN_OR_RETURN(options, ReadParamsFile(params_file_));
  }
  return ApplyOptionFlags(options, [this](std::string_view flag) -> std::optional<std::string> {
    if (!Given(flag)) return std::nullopt;
    return texts_.find(flag)->second;
  });
}

nlohmann::json OptionValueJson(const OptionValue& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

nlohmann::json OptionsJson(const EncoderOptions& options) {
  nlohmann::json out = nlohmann::json::object();
  for (const OptionSpec& spec : OptionTable()) out[spec.key] = OptionValueJson(spec.get(options));
  return out;
}

Status ApplyOptionsJson(const nlohmann::json& object, EncoderOptions& options) {
  if (!object.is_object()) return InvalidArgumentError("the options are not a JSON object");
  for (const auto& [key, value] : object.items()) {
    const OptionSpec* spec = FindOption(key);
    if (!spec || key != spec->key)
      return InvalidArgumentError("unknown option key '" + key +
                                  "' (the keys are listed by `famc options`)");
    OptionValue typed;
    if (value.is_boolean())
      typed = value.get<bool>();
    else if (value.is_number_unsigned())
      typed = value.get<uint64_t>();
    else if (value.is_number_integer())
      typed = value.get<int64_t>();
    else if (value.is_number_float())
      typed = value.get<double>();
    else if (value.is_string())
      typed = value.get<std::string>();
    else
      return InvalidArgumentError("option " + key + ": " + JsonTypeName(value) +
                                  " is not a value (allowed " + OptionRangeText(*spec) + ")");
    FAMC_RETURN_IF_ERROR(SetOption(options, *spec, typed));
  }
  return options.Validate();
}

StatusOr<EncoderOptions> ReadParamsFile(const std::string& path) {
  auto bytes = ReadFileBytes(path, kMaxParamsFileBytes);
  if (!bytes.ok()) return bytes.status().WithContext("--params");
  const nlohmann::json json = nlohmann::json::parse(bytes->begin(), bytes->end(), nullptr, false);
  if (json.is_discarded() || !json.is_object())
    return ParseError("--params " + path + ": not a JSON object");
  const bool nested = json.contains("params");
  EncoderOptions options;
  if (Status s = ApplyOptionsJson(nested ? json["params"] : json, options); !s.ok()) {
    return s.WithContext("--params " + path +
                         (nested ? std::string(" (its \"params\")")
                                 : std::string(" (no \"params\" object: read as the options)")));
  }
  return options;
}

std::vector<std::string> KeysSetExplicitly(const EncoderFlags& flags, std::string_view spec) {
  std::vector<std::string> keys;
  for (const OptionSpec& row : OptionTable())
    if (flags.Given(row.flag)) keys.push_back(row.key);
  while (!spec.empty()) {
    const size_t comma = spec.find(',');
    const std::string_view item = spec.substr(0, comma);
    spec = comma == std::string_view::npos ? std::string_view() : spec.substr(comma + 1);
    const size_t equals = item.find('=');
    if (equals == std::string_view::npos) continue;
    if (const OptionSpec* row = FindOption(item.substr(0, equals))) keys.push_back(row->key);
  }
  return keys;
}

Status PinSweptOptions(const std::vector<std::string>& keys, RdSweepOptions& sweep) {
  for (const std::string& key : keys) {
    if (key == "qt")
      return InvalidArgumentError(
          "qt is swept (qt = qr + an offset): set qw, qr or the cluster count instead");
    if (key == "qw") {  // the grid's qw values, and the joint search's qw bounds
      sweep.qw_values = {sweep.base.qw};
      sweep.qw_min = sweep.qw_max = sweep.base.qw;
    }
    if (key == "qr") sweep.qr_values = {sweep.base.qr};
    // Quarter bits given: each swept qr also at qr + qr_quarters / 4.
    if (key == "qr_quarters" && sweep.base.qr_quarters > 0)
      sweep.qr_quarters = {sweep.base.qr_quarters};
    if (key == "target_clusters") sweep.cluster_counts = {sweep.base.target_clusters};
  }
  return Status::Ok();
}

}  // namespace famc::cli
