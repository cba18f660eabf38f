// Entropy-coder throughput. Items are bins (or bytes for CRC32); read Mbins/s off items_per_second.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "entropy/binarization.h"
#include "entropy/cabac.h"
#include "bitstream/crc32.h"

namespace famc {
namespace {

constexpr size_t kBins = 1 << 20;
constexpr int kContexts = 16;

std::vector<int> SkewedBits(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution bit(0.15);
  std::vector<int> bits(kBins);
  for (int& b : bits) b = bit(rng) ? 1 : 0;
  return bits;
}

std::vector<uint8_t> EncodeModelBins(const std::vector<int>& bits) {
  BinEncoder encoder;
  std::vector<BinModel> models(kContexts);
  for (size_t i = 0; i < bits.size(); ++i) encoder.Encode(bits[i], models[i % kContexts]);
  return encoder.Finish();
}

void BM_EncodeModelBins(benchmark::State& state) {
  const std::vector<int> bits = SkewedBits(1);
  for (auto _ : state) benchmark::DoNotOptimize(EncodeModelBins(bits));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBins));
}
BENCHMARK(BM_EncodeModelBins);

void BM_DecodeModelBins(benchmark::State& state) {
  const std::vector<uint8_t> bytes = EncodeModelBins(SkewedBits(1));
  for (auto _ : state) {
    BinDecoder decoder(bytes);
    std::vector<BinModel> models(kContexts);
    int sum = 0;
    for (size_t i = 0; i < kBins; ++i) sum += decoder.Decode(models[i % kContexts]);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBins));
}
BENCHMARK(BM_DecodeModelBins);

void BM_EncodeBypassBins(benchmark::State& state) {
  const std::vector<int> bits = SkewedBits(2);
  for (auto _ : state) {
    BinEncoder encoder;
    for (int b : bits) encoder.EncodeBypass(b);
    benchmark::DoNotOptimize(encoder.Finish());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBins));
}
BENCHMARK(BM_EncodeBypassBins);

void BM_DecodeBypassBins(benchmark::State& state) {
  BinEncoder encoder;
  for (int b : SkewedBits(2)) encoder.EncodeBypass(b);
  const std::vector<uint8_t> bytes = encoder.Finish();
  for (auto _ : state) {
    BinDecoder decoder(bytes);
    int sum = 0;
    for (size_t i = 0; i < kBins; ++i) sum += decoder.DecodeBypass();
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBins));
}
BENCHMARK(BM_DecodeBypassBins);

// Items are values here (about 2.5 bins each for this geometric source).
void BM_SignedCoderDecode(benchmark::State& state) {
  std::mt19937_64 rng(3);
  std::geometric_distribution<int> geometric(0.4);
  std::vector<int64_t> values(kBins / 4);
  for (int64_t& v : values) v = (rng() & 1) ? geometric(rng) : -geometric(rng);
  SignedCoder coder;
  BinEncoder encoder;
  for (int64_t v : values) coder.Encode(encoder, v);
  const std::vector<uint8_t> bytes = encoder.Finish();
  for (auto _ : state) {
    BinDecoder decoder(bytes);
    SignedCoder decoder_coder;
    int64_t sum = 0;
    for (size_t i = 0; i < values.size(); ++i) sum += decoder_coder.Decode(decoder);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * values.size()));
}
BENCHMARK(BM_SignedCoderDecode);

void BM_Crc32(benchmark::State& state) {
  std::vector<uint8_t> bytes(1 << 20);
  std::mt19937 rng(4);
  for (uint8_t& b : bytes) b = static_cast<uint8_t>(rng());
  for (auto _ : state) benchmark::DoNotOptimize(Crc32(bytes));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_Crc32);

}  // namespace
}  // namespace famc

BENCHMARK_MAIN();
