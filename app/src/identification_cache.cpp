#include "app/identification_cache.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace b747::app {
namespace {

// The first 8 bytes say what the file holds: a data set, or a factor.
constexpr char kDataMagic[8] = {'B', '7', '4', '7', 'I', 'D', '0', '1'};
constexpr char kFactorMagic[8] = {'B', '7', '4', '7', 'R', 'F', '0', '1'};

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

template <class T> void put(std::ofstream& out, const T& value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}
template <class T> bool get(std::ifstream& in, T& value) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&value), sizeof value));
}

void put_matrix(std::ofstream& out, const Eigen::MatrixXd& m) {
  put(out, static_cast<std::int64_t>(m.rows()));
  put(out, static_cast<std::int64_t>(m.cols()));
  out.write(reinterpret_cast<const char*>(m.data()), static_cast<std::streamsize>(sizeof(double) * m.size()));
}
bool get_matrix(std::ifstream& in, Eigen::MatrixXd& m) {
  std::int64_t rows = 0, cols = 0;
  if (!get(in, rows) || !get(in, cols) || rows < 0 || cols < 0 || rows > 1000 || cols > 100'000'000 / (rows + 1))
    return false;
  m.resize(rows, cols);
  return static_cast<bool>(in.read(reinterpret_cast<char*>(m.data()), static_cast<std::streamsize>(sizeof(double) * m.size())));
}

std::filesystem::path environment_directory() {
  if (const char* dir = std::getenv("B747SIM_CACHE_DIR")) {
    const std::string d(dir);
    return d.empty() || d == "off" ? std::filesystem::path() : std::filesystem::path(d);
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "b747sim";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "b747sim";
  return {};
}

}  // namespace

IdentificationCache::IdentificationCache(std::filesystem::path directory) : directory_(std::move(directory)) {}

IdentificationCache IdentificationCache::from_environment() { return IdentificationCache(environment_directory()); }

std::filesystem::path IdentificationCache::file_for(const std::string& key) const {
  char name[32];
  std::snprintf(name, sizeof name, "id-%016llx.bin", static_cast<unsigned long long>(fnv1a(key)));
  return directory_ / name;
}

std::optional<IdentificationData> IdentificationCache::load(const std::string& key) const {
  std::vector<Eigen::MatrixXd> m = read(key, kDataMagic, 2);
  if (m.size() != 2 || m[0].cols() != m[1].cols()) return std::nullopt;
  return IdentificationData{std::move(m[0]), std::move(m[1])};
}

bool IdentificationCache::store(const std::string& key, const IdentificationData& data) const {
  return write(key, kDataMagic, {&data.u, &data.y});
}

std::optional<Eigen::MatrixXd> IdentificationCache::load_factor(const std::string& key) const {
  std::vector<Eigen::MatrixXd> m = read(key, kFactorMagic, 1);
  if (m.size() != 1 || m[0].rows() != m[0].cols()) return std::nullopt;
  return std::move(m[0]);
}

bool IdentificationCache::store_factor(const std::string& key, const Eigen::MatrixXd& factor) const {
  return write(key, kFactorMagic, {&factor});
}

std::vector<Eigen::MatrixXd> IdentificationCache::read(const std::string& key, const char (&kind)[8],
                                                       std::size_t count) const {
  if (!enabled()) return {};
  std::ifstream in(file_for(key), std::ios::binary);
  if (!in) return {};
  char magic[sizeof kind];
  std::uint64_t key_size = 0;
  if (!in.read(magic, sizeof magic) || std::string(magic, sizeof magic) != std::string(kind, sizeof kind) ||
      !get(in, key_size) || key_size != key.size())
    return {};
  std::string stored(key_size, '\0');
  if (!in.read(stored.data(), static_cast<std::streamsize>(key_size)) || stored != key) return {};
  std::vector<Eigen::MatrixXd> matrices(count);
  for (Eigen::MatrixXd& m : matrices)
    if (!get_matrix(in, m)) return {};
  return matrices;
}

bool IdentificationCache::write(const std::string& key, const char (&kind)[8],
                                std::initializer_list<const Eigen::MatrixXd*> matrices) const {
  if (!enabled()) return false;
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  const std::filesystem::path target = file_for(key);
  std::filesystem::path temporary = target;
  temporary += ".tmp" + std::to_string(static_cast<long long>(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out.write(kind, sizeof kind);
    put(out, static_cast<std::uint64_t>(key.size()));
    out.write(key.data(), static_cast<std::streamsize>(key.size()));
    for (const Eigen::MatrixXd* m : matrices) put_matrix(out, *m);
    if (!out.flush()) {
      std::filesystem::remove(temporary, ec);
      return false;
    }
  }
  std::filesystem::rename(temporary, target, ec);
  if (ec) std::filesystem::remove(temporary, ec);
  return !ec;
}

}  // namespace b747::app
