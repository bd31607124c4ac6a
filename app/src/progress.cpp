#include "app/progress.h"

#include <unistd.h>

namespace b747::app {

bool stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

Progress::Progress(double end_s, bool enabled)
    : end_s_(end_s), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void Progress::update(double t_s) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double wall_s = std::chrono::duration<double>(now - start_).count();
  const int width = 30;
  const int filled = end_s_ > 0 ? static_cast<int>(width * t_s / end_s_) : width;
  char bar[width + 1];
  for (int i = 0; i < width; ++i) bar[i] = i < filled ? '=' : ' ';
  bar[width] = '\0';
  std::fprintf(stderr, "\r[%s] t = %7.2f / %.0f s  %6.0fx real time", bar, t_s, end_s_,
               wall_s > 0 ? t_s / wall_s : 0.0);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_) return;
  std::fprintf(stderr, "\r%72s\r", "");
  std::fflush(stderr);
}

}  // namespace b747::app
