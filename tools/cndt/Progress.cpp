#include "Progress.h"

#include <algorithm>
#include <cstdio>

#include "Console.h"

namespace cndt::cli {

ScanProgress::Style ScanProgress::styleFor(bool quiet) {
  if (quiet) return Style::Off;
  return isTerminal(stderr) ? Style::Bar : Style::Lines;
}

ScanProgress::ScanProgress(size_t total_scans, Style style, std::string label)
    : total_(total_scans), style_(style), label_(std::move(label)), start_(std::chrono::steady_clock::now()) {}

double ScanProgress::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string ScanProgress::rateAndEta(size_t done, double elapsed) const {
  if (done == 0 || elapsed <= 0.0) return "";
  const double rate = static_cast<double>(done) / elapsed;
  char text[96];
  std::snprintf(text, sizeof(text), "%.2f scans/s", rate);
  std::string out = text;
  if (done < total_) out += ", " + formatDuration(static_cast<double>(total_ - done) / rate) + " left";
  return out;
}

void ScanProgress::update(size_t done) {
  if (style_ == Style::Off || total_ == 0) return;
  done = std::min(done, total_);
  const double elapsed = elapsedSeconds();
  if (style_ == Style::Lines) {
    const size_t decile = done * 10 / total_;
    if (decile <= last_decile_ && done != total_) return;
    if (done == total_ && last_decile_ == 10) return;
    last_decile_ = decile;
    const std::string rate = rateAndEta(done, elapsed);
    std::fprintf(stderr, "cndt %s: %zu/%zu scans (%zu%%)%s%s\n", label_.c_str(), done, total_,
                 done * 100 / total_, rate.empty() ? "" : ", ", rate.c_str());
    std::fflush(stderr);
    return;
  }
  // Bar: at most ten redraws a second, but always the last one.
  if (done != total_ && last_draw_s_ >= 0.0 && elapsed - last_draw_s_ < 0.1) return;
  last_draw_s_ = elapsed;
  constexpr size_t kWidth = 30;
  const size_t filled = done * kWidth / total_;
  std::string bar(filled, '#');
  bar.append(kWidth - filled, '.');
  std::string rate = rateAndEta(done, elapsed);
  std::replace(rate.begin(), rate.end(), ',', ' ');
  // Trailing spaces overwrite what a longer previous line left behind.
  std::fprintf(stderr, "\rcndt %s [%s] %zu/%zu scans  %s    ", label_.c_str(), bar.c_str(), done, total_,
               rate.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ScanProgress::finish() {
  if (style_ == Style::Bar && drawn_) {
    std::fputc('\n', stderr);
    std::fflush(stderr);
  }
  drawn_ = false;
}

}  // namespace cndt::cli
