#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "famc/rd_curve.h"

namespace famc::bench {
namespace {

std::vector<std::string> Ordered(const std::vector<BenchPoint>& points, bool sequences) {
  std::vector<std::string> out;
  for (const BenchPoint& p : points) {
    const std::string& name = sequences ? p.sequence : p.codec;
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  return out;
}

std::string Fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string Cell(const std::optional<double>& v) { return v ? Fixed(*v, 2) : "n/a"; }

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Status Check(const std::ofstream& out, const std::filesystem::path& file) {
  return out ? Status::Ok() : IoError("cannot write " + file.string());
}

}  // namespace

std::vector<BenchPoint> KgFront(const std::vector<BenchPoint>& points, const std::string& sequence,
                                const std::string& codec) {
  std::vector<BenchPoint> mine;
  for (const BenchPoint& p : points)
    if (p.sequence == sequence && p.codec == codec && p.kg > 0) mine.push_back(p);
  return ParetoFront(mine, &BenchPoint::bpfv, &BenchPoint::kg);
}

std::optional<double> BpfvAtKg(const std::vector<BenchPoint>& front, double kg) {
  for (size_t i = 0; i + 1 < front.size(); ++i) {
    const BenchPoint& a = front[i];
    const BenchPoint& b = front[i + 1];
    if (a.kg >= kg && b.kg <= kg) {
      const double t = (std::log(a.kg) - std::log(kg)) / (std::log(a.kg) - std::log(b.kg));
      return a.bpfv + t * (b.bpfv - a.bpfv);
    }
  }
  return std::nullopt;
}

Status WriteCsv(const std::filesystem::path& file, const std::vector<BenchPoint>& points) {
  std::ofstream out(file);
  out << "sequence,codec,setting,vertices,frames,bytes,bpfv,kg,sted,sted_s,sted_t,"
         "encode_s,decode_s,encode_fps,decode_fps,decode_MBps\n";
  for (const BenchPoint& p : points) {
    out << p.sequence << ',' << p.codec << ",\"" << p.setting << "\"," << p.vertices << ','
        << p.frames << ',' << p.bytes << ',' << Fixed(p.bpfv, 4) << ',' << Fixed(p.kg, 5) << ','
        << p.sted << ',' << p.sted_s << ',' << p.sted_t << ',' << Fixed(p.encode_seconds, 4) << ','
        << Fixed(p.decode_seconds, 5) << ',' << Fixed(p.EncodeFps(), 1) << ','
        << Fixed(p.DecodeFps(), 1) << ',' << Fixed(p.DecodeMBps(), 1) << '\n';
  }
  return Check(out, file);
}

Status WriteMarkdown(const std::filesystem::path& file, const std::vector<BenchPoint>& points,
                     const std::vector<DecodeRace>& races, const std::string& environment) {
  std::ofstream out(file);
  const auto sequences = Ordered(points, true);
  const auto codecs = Ordered(points, false);
  out << "# FAMC against what users would pick instead\n\n" << environment << "\n";
  out << "Rates are whole file (bpfv = 8 bytes / (V F)): connectivity and first frame are "
         "counted for every codec. Draco: one independent .drc per frame, connectivity in every "
         "frame (as shipped per frame). meshoptimizer: index buffer once, one vertex buffer per "
         "frame. zstd: one stream. KG in percent. bpfv at a KG is interpolated linearly in "
         "(bpfv, log KG) between the two neighbouring Pareto points; n/a: outside the swept "
         "range.\n\n";
  for (double target : {0.1, 0.5}) {
    out << "## bpfv needed for KG " << Fixed(target, 1) << "\n\n| codec |";
    for (const auto& s : sequences) out << ' ' << s << " |";
    out << "\n|---|";
    for (size_t i = 0; i < sequences.size(); ++i) out << "---:|";
    out << '\n';
    for (const auto& c : codecs) {
      out << "| " << c << " |";
      for (const auto& s : sequences)
        out << ' ' << Cell(BpfvAtKg(KgFront(points, s, c), target)) << " |";
      out << '\n';
    }
    out << '\n';
  }
  out << "## Decode speed, FAMC against Draco in one process\n\n"
         "Each row: the famc-improved point and the Draco setting that first reach KG 0.5, both "
         "whole sequences decoded alternately (FAMC, Draco, FAMC, ...) in the same process, "
         "fastest of the rounds; frames/s and MB/s of decoded float positions. Ratio = FAMC "
         "throughput / Draco throughput (> 1: FAMC decodes faster). Load: 1-minute load "
         "average before / after the race.\n\n"
         "| sequence | FAMC point | Draco | rounds | FAMC fps | FAMC MB/s | Draco fps | Draco "
         "MB/s | FAMC / Draco | load |\n|---|---|---|---:|---:|---:|---:|---:|---:|---|\n";
  for (const DecodeRace& r : races)
    out << "| " << r.sequence << " | " << r.famc_setting << " | " << r.draco_codec << " "
        << r.draco_setting << " | " << r.rounds << " | " << Fixed(r.FamcFps(), 0) << " | "
        << Fixed(r.FamcMBps(), 1) << " | " << Fixed(r.DracoFps(), 0) << " | "
        << Fixed(r.DracoMBps(), 1) << " | " << Fixed(r.FamcOverDraco(), 2) << "x | "
        << Fixed(r.load_before, 1) << " / " << Fixed(r.load_after, 1) << " |\n";
  out << "\n## Decode speed of every codec (median over the Pareto points, frames/s; MB/s of "
         "float positions; measured minutes apart, so ratios are noisier than the race above)\n\n"
         "| sequence | codec | decode fps | decode MB/s | encode fps | FAMC-improved decode / "
         "this |\n|---|---|---:|---:|---:|---:|\n";
  for (const auto& s : sequences) {
    const auto famc = KgFront(points, s, "famc-improved");
    std::vector<double> famc_fps;
    for (const auto& p : famc) famc_fps.push_back(p.DecodeFps());
    const double famc_median = Median(famc_fps);
    for (const auto& c : codecs) {
      std::vector<double> fps, mbps, enc;
      for (const auto& p : KgFront(points, s, c)) {
        fps.push_back(p.DecodeFps());
        mbps.push_back(p.DecodeMBps());
        enc.push_back(p.EncodeFps());
      }
      if (fps.empty()) continue;
      out << "| " << s << " | " << c << " | " << Fixed(Median(fps), 0) << " | "
          << Fixed(Median(mbps), 1) << " | " << Fixed(Median(enc), 1) << " | "
          << (famc_median > 0 && Median(fps) > 0 ? Fixed(famc_median / Median(fps), 2) + "x"
                                                 : std::string("n/a"))
          << " |\n";
    }
  }
  out << "\n## Every Pareto point\n\n| sequence | codec | setting | bpfv | KG | STED | STED_s | "
         "STED_t | enc s | dec s | dec fps | dec MB/s |\n"
         "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& s : sequences)
    for (const auto& c : codecs)
      for (const auto& p : KgFront(points, s, c))
        out << "| " << s << " | " << c << " | " << p.setting << " | " << Fixed(p.bpfv, 3) << " | "
            << Fixed(p.kg, 4) << " | " << Fixed(p.sted, 5) << " | " << Fixed(p.sted_s, 5) << " | "
            << Fixed(p.sted_t, 3) << " | " << Fixed(p.encode_seconds, 3) << " | "
            << Fixed(p.decode_seconds, 4) << " | " << Fixed(p.DecodeFps(), 0) << " | "
            << Fixed(p.DecodeMBps(), 1) << " |\n";
  return Check(out, file);
}

Status WritePlots(const std::filesystem::path& folder, const std::vector<BenchPoint>& points) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) return IoError("cannot create " + folder.string() + ": " + error.message());
  const bool have_gnuplot = std::system("gnuplot --version > /dev/null 2>&1") == 0;
  for (const auto& s : Ordered(points, true)) {
    const std::filesystem::path data = folder / (s + ".dat");
    const std::filesystem::path script = folder / (s + ".gp");
    std::ofstream dat(data);
    std::ostringstream plot;
    int index = 0;
    for (const auto& c : Ordered(points, false)) {
      const auto front = KgFront(points, s, c);
      if (front.empty()) continue;
      dat << "# " << c << "\n";
      for (const auto& p : front) dat << p.bpfv << ' ' << p.kg << '\n';
      dat << "\n\n";
      plot << (index ? ", \\\n     " : "plot ") << '"' << data.filename().string() << "\" index "
           << index << " with linespoints lw 2 pt " << (index % 7 + 1) << " title \"" << c << '"';
      ++index;
    }
    FAMC_RETURN_IF_ERROR(Check(dat, data));
    std::ofstream gp(script);
    gp << "set terminal pngcairo size 960,640 font \"sans,11\"\n"
       << "set output \"rd-" << s << ".png\"\n"
       << "set title \"" << s << ": rate-distortion (whole file)\"\n"
       << "set xlabel \"rate [bpfv, bits per frame and vertex]\"\n"
       << "set ylabel \"KG error [%] (log scale)\"\nset logscale xy\nset grid xtics ytics mxtics "
          "mytics\n"
       << "set key outside right top\n"
       << plot.str() << '\n';
    FAMC_RETURN_IF_ERROR(Check(gp, script));
  }
  if (!have_gnuplot) return NotFoundError("gnuplot not found: wrote the scripts only");
  for (const auto& s : Ordered(points, true)) {
    const std::string command = "cd '" + folder.string() + "' && gnuplot '" + s + ".gp'";
    if (std::system(command.c_str()) != 0) return InternalError("gnuplot failed on " + s + ".gp");
  }
  return Status::Ok();
}

}  // namespace famc::bench
