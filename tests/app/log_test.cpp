#include "app/run_log.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

// Reads the files back through the plain HDF5 C API, independently of the writer's code.
namespace b747::app {
namespace {

std::filesystem::path test_file(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(B747SIM_BINARY_DIR) / "test-logs";
  std::filesystem::create_directories(dir);
  return dir / name;
}

// Owns an id opened by the reader; closes it with H5Oclose/H5Aclose/H5Fclose as fits.
class Id {
 public:
  explicit Id(hid_t id) : id_(id) {
    if (id_ < 0) throw std::runtime_error("HDF5 open failed in the test reader");
  }
  ~Id() {
    switch (H5Iget_type(id_)) {
      case H5I_FILE: H5Fclose(id_); break;
      case H5I_ATTR: H5Aclose(id_); break;
      case H5I_DATASPACE: H5Sclose(id_); break;
      case H5I_DATATYPE: H5Tclose(id_); break;
      case H5I_GENPROP_LST: H5Pclose(id_); break;
      default: H5Oclose(id_); break;
    }
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
};

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path)
      : file_(H5Fopen(path.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}

  hsize_t length(const std::string& path) const {
    Id dataset(H5Dopen2(file_, path.c_str(), H5P_DEFAULT));
    Id space(H5Dget_space(dataset));
    EXPECT_EQ(H5Sget_simple_extent_ndims(space), 1) << path;
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    return n;
  }
  template <class T>
  std::vector<T> read(const std::string& path, hid_t memory_type, H5T_class_t expected) const {
    Id dataset(H5Dopen2(file_, path.c_str(), H5P_DEFAULT));
    Id type(H5Dget_type(dataset));
    EXPECT_EQ(H5Tget_class(type), expected) << path;
    std::vector<T> values(length(path));
    if (!values.empty()) {
      EXPECT_GE(H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
    }
    return values;
  }
  std::vector<double> doubles(const std::string& path) const {
    return read<double>(path, H5T_NATIVE_DOUBLE, H5T_FLOAT);
  }
  std::vector<std::int32_t> ints(const std::string& path) const {
    Id dataset(H5Dopen2(file_, path.c_str(), H5P_DEFAULT));
    Id type(H5Dget_type(dataset));
    EXPECT_EQ(H5Tget_size(type), 4u) << path;
    return read<std::int32_t>(path, H5T_NATIVE_INT32, H5T_INTEGER);
  }
  std::vector<std::string> strings(const std::string& path) const {
    Id dataset(H5Dopen2(file_, path.c_str(), H5P_DEFAULT));
    Id type(H5Dget_type(dataset));
    EXPECT_TRUE(H5Tis_variable_str(type) > 0) << path;
    EXPECT_EQ(H5Tget_cset(type), H5T_CSET_UTF8) << path;
    std::vector<char*> raw(length(path));
    if (!raw.empty()) H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data());
    std::vector<std::string> out(raw.begin(), raw.end());
    Id space(H5Dget_space(dataset));
    if (!raw.empty()) H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
    return out;
  }

  std::string string_attribute(const std::string& object, const std::string& name) const {
    Id attribute(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT));
    Id type(H5Aget_type(attribute));
    EXPECT_TRUE(H5Tis_variable_str(type) > 0) << object << " " << name;
    EXPECT_EQ(H5Tget_cset(type), H5T_CSET_UTF8) << object << " " << name;
    Id space(H5Aget_space(attribute));
    EXPECT_EQ(H5Sget_simple_extent_type(space), H5S_SCALAR) << object << " " << name;
    char* raw = nullptr;
    H5Aread(attribute, type, &raw);
    std::string out = raw ? raw : "";
    H5free_memory(raw);
    return out;
  }
  std::vector<std::string> string_array_attribute(const std::string& object,
                                                  const std::string& name) const {
    Id attribute(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT));
    Id type(H5Aget_type(attribute));
    Id space(H5Aget_space(attribute));
    std::vector<char*> raw(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Aread(attribute, type, raw.data());
    std::vector<std::string> out(raw.begin(), raw.end());
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
    return out;
  }
  template <class T>
  T number_attribute(const std::string& object, const std::string& name, hid_t memory_type) const {
    Id attribute(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT));
    T value{};
    EXPECT_GE(H5Aread(attribute, memory_type, &value), 0) << object << " " << name;
    return value;
  }
  bool has_attribute(const std::string& object, const std::string& name) const {
    return H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
  }
  std::vector<std::string> root_attributes_in_creation_order() const {
    H5O_info_t info;
    H5Oget_info2(file_, &info, H5O_INFO_NUM_ATTRS);
    std::vector<std::string> names;
    for (hsize_t i = 0; i < info.num_attrs; ++i) {
      char name[256];
      H5Aget_name_by_idx(file_, ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, name, sizeof name,
                         H5P_DEFAULT);
      names.emplace_back(name);
    }
    return names;
  }
  hid_t file() const { return file_; }

 private:
  Id file_;
};

// A value no sample shares: exact in binary, so the comparison can be exact.
double value_of(std::size_t sample, std::size_t channel) {
  return static_cast<double>(sample) * 0.25 + static_cast<double>(channel) * 1.0e4 - 3.5;
}

constexpr std::size_t kBlock = 64;
constexpr std::size_t kPlantSamples = 1000;  // 15 full blocks and a partial one
constexpr std::size_t kChannels = 5;

// Writes a 100 Hz /plant, a 10 Hz /control and a 10 Hz /fdi, then closes as completed.
void write_round_trip(const std::filesystem::path& path) {
  RunLog log(path, LogOptions{.block_samples = kBlock, .deflate_level = 4});
  log.set_attribute("scenario", "name: roundtrip\nduration_s: 10\n");
  log.set_attribute("seed", std::uint64_t{18446744073709551557ull});
  log.set_attribute("dt_s", 0.01);
  log.set_attribute("tick_count", static_cast<int>(kPlantSamples));
  LogGroup& plant = log.group("/plant", 100.0);
  std::vector<Channel> channels;
  channels.push_back(plant.add("h_m", "m", "altitude above MSL"));
  channels.push_back(plant.add("V_tas_mps", "m/s"));
  channels.push_back(plant.add("surfaces/stabilizer", "deg", "stabilizer deflection"));
  channels.push_back(plant.add("commands/stabilizer", "deg"));
  channels.push_back(plant.add("surfaces/upper_rudder", "deg"));
  ASSERT_EQ(channels.size(), kChannels);
  LogGroup& control = log.group("/control", 10.0);
  const Channel h_ref = control.add("reference/h_ref_m", "m", "altitude reference");
  LogGroup& fdi = log.group("/fdi", 10.0);
  const IntChannel mode = fdi.add_int("mode", "1", "classified fault mode");
  fdi.set_attribute(mode, "labels", {"nominal", "stabilizer_runaway", "rudder_loss"});
  const Channel weight = fdi.add("weights/nominal", "1");

  for (std::size_t k = 0; k < kPlantSamples; ++k) {
    const double t = static_cast<double>(k) * 0.01;
    plant.begin_sample(t);
    for (std::size_t c = 0; c < kChannels; ++c) plant.set(channels[c], value_of(k, c));
    if (k % 10 == 0) {
      control.begin_sample(t);
      control.set(h_ref, 9000.0 + static_cast<double>(k));
      fdi.begin_sample(t);
      fdi.set(mode, static_cast<std::int32_t>(k / 10 % 4) - 1);
      fdi.set(weight, 1.0 / static_cast<double>(k + 1));
    }
    if (k == 500) log.event(t, "fault_injected", "stabilizer runaway — 2°/s");
  }
  EXPECT_EQ(plant.samples(), kPlantSamples);
  log.close(RunStatus::completed, "reached the end of the scenario");
}

TEST(RunLog, RoundTripAcrossBlockFlushes) {
  const auto path = test_file("log_roundtrip.h5");
  write_round_trip(path);
  Reader r(path);

  const std::vector<double> time = r.doubles("/plant/time_s");
  ASSERT_EQ(time.size(), kPlantSamples);  // exactly N: no padding to the chunk length
  for (std::size_t k = 0; k < kPlantSamples; ++k) {
    ASSERT_EQ(time[k], static_cast<double>(k) * 0.01) << k;
  }
  const char* names[kChannels] = {"h_m", "V_tas_mps", "surfaces/stabilizer",
                                  "commands/stabilizer", "surfaces/upper_rudder"};
  for (std::size_t c = 0; c < kChannels; ++c) {
    const std::string dataset = std::string("/plant/") + names[c];
    const std::vector<double> values = r.doubles(dataset);
    ASSERT_EQ(values.size(), kPlantSamples) << dataset;
    for (std::size_t k = 0; k < kPlantSamples; ++k) {
      ASSERT_EQ(values[k], value_of(k, c)) << dataset << " sample " << k;
    }
    EXPECT_EQ(r.string_attribute(dataset, "time_axis"), "/plant/time_s");
  }
  EXPECT_EQ(r.string_attribute("/plant/h_m", "units"), "m");
  EXPECT_EQ(r.string_attribute("/plant/h_m", "description"), "altitude above MSL");
  EXPECT_EQ(r.string_attribute("/plant/V_tas_mps", "units"), "m/s");
  EXPECT_FALSE(r.has_attribute("/plant/V_tas_mps", "description"));
  EXPECT_EQ(r.string_attribute("/plant/surfaces/stabilizer", "units"), "deg");
  EXPECT_EQ(r.string_attribute("/plant/time_s", "units"), "s");
  EXPECT_EQ(r.number_attribute<double>("/plant", "rate_hz", H5T_NATIVE_DOUBLE), 100.0);
  EXPECT_EQ(r.number_attribute<double>("/control", "rate_hz", H5T_NATIVE_DOUBLE), 10.0);

  const std::vector<double> control_time = r.doubles("/control/time_s");
  const std::vector<double> h_ref = r.doubles("/control/reference/h_ref_m");
  ASSERT_EQ(control_time.size(), kPlantSamples / 10);
  ASSERT_EQ(h_ref.size(), kPlantSamples / 10);
  for (std::size_t j = 0; j < control_time.size(); ++j) {
    EXPECT_EQ(control_time[j], static_cast<double>(10 * j) * 0.01);
    EXPECT_EQ(h_ref[j], 9000.0 + static_cast<double>(10 * j));
  }
  EXPECT_EQ(r.string_attribute("/control/reference/h_ref_m", "time_axis"), "/control/time_s");

  const std::vector<std::int32_t> mode = r.ints("/fdi/mode");
  const std::vector<double> weight = r.doubles("/fdi/weights/nominal");
  ASSERT_EQ(mode.size(), kPlantSamples / 10);
  ASSERT_EQ(r.doubles("/fdi/time_s").size(), kPlantSamples / 10);
  for (std::size_t j = 0; j < mode.size(); ++j) {
    EXPECT_EQ(mode[j], static_cast<std::int32_t>(j % 4) - 1);
    EXPECT_EQ(weight[j], 1.0 / static_cast<double>(10 * j + 1));
  }
  EXPECT_EQ(r.string_array_attribute("/fdi/mode", "labels"),
            (std::vector<std::string>{"nominal", "stabilizer_runaway", "rudder_loss"}));

  EXPECT_EQ(r.string_attribute("/", "scenario"), "name: roundtrip\nduration_s: 10\n");
  EXPECT_EQ(r.number_attribute<std::uint64_t>("/", "seed", H5T_NATIVE_UINT64),
            18446744073709551557ull);
  EXPECT_EQ(r.number_attribute<double>("/", "dt_s", H5T_NATIVE_DOUBLE), 0.01);
  EXPECT_EQ(r.number_attribute<std::int64_t>("/", "tick_count", H5T_NATIVE_INT64), 1000);
  EXPECT_EQ(r.number_attribute<std::int64_t>("/", "log_format_version", H5T_NATIVE_INT64), 1);
  EXPECT_FALSE(r.string_attribute("/", "version").empty());
  EXPECT_EQ(r.string_attribute("/", "status"), "completed");
  EXPECT_EQ(r.string_attribute("/", "message"), "reached the end of the scenario");

  EXPECT_EQ(r.doubles("/events/time_s"), std::vector<double>{5.0});
  EXPECT_EQ(r.strings("/events/kind"), std::vector<std::string>{"fault_injected"});
  EXPECT_EQ(r.strings("/events/text"), std::vector<std::string>{"stabilizer runaway — 2°/s"});
}

// The log encodes its chunks itself (shuffle, then deflate with incompressible byte planes
// stored); HDF5's own filter pipeline decodes them here. Full-entropy doubles (every byte
// plane stored), a constant (every plane compressed) and a smooth signal (both kinds), an
// int32 channel, a partial last block, at every kind of level. Constant chunks reuse the
// encoding of an earlier equal one: three constant series, two of them equal, interleaved.
TEST(RunLog, SelfEncodedChunksDecodeBitExactlyThroughHdf5) {
  constexpr std::size_t kSmallBlock = 512, kSamples = 1300;
  for (const int level : {0, 1, 6}) {
    const auto path = test_file("log_codec_" + std::to_string(level) + ".h5");
    std::mt19937_64 bits(17u + static_cast<unsigned>(level));
    std::vector<std::uint64_t> noise(kSamples);
    std::vector<std::int32_t> ints(kSamples);
    for (std::size_t k = 0; k < kSamples; ++k) {
      noise[k] = bits();
      ints[k] = static_cast<std::int32_t>(bits() >> 33) - (1 << 30);
    }
    auto smooth = [](std::size_t k) { return 250.0 + 3.0 * std::sin(0.01 * static_cast<double>(k)); };
    {
      RunLog log(path, LogOptions{.block_samples = kSmallBlock, .deflate_level = level});
      LogGroup& g = log.group("/g", 100.0);
      const Channel noisy = g.add("noise", "1");
      const Channel constant = g.add("constant", "m");
      const Channel zero = g.add("zero", "m");
      const Channel same = g.add("same_constant", "m");
      const Channel wave = g.add("smooth", "m");
      const IntChannel counts = g.add_int("ints", "1");
      for (std::size_t k = 0; k < kSamples; ++k) {
        g.begin_sample(static_cast<double>(k));
        g.set(noisy, std::bit_cast<double>(noise[k]));
        g.set(constant, 980.0);
        g.set(zero, 0.0);
        g.set(same, 980.0);
        g.set(wave, smooth(k));
        g.set(counts, ints[k]);
      }
      log.close(RunStatus::completed, "codec");
    }
    Reader r(path);
    const std::vector<double> noisy = r.doubles("/g/noise");
    const std::vector<double> constant = r.doubles("/g/constant");
    const std::vector<double> zero = r.doubles("/g/zero");
    const std::vector<double> same = r.doubles("/g/same_constant");
    const std::vector<double> wave = r.doubles("/g/smooth");
    const std::vector<std::int32_t> counts = r.ints("/g/ints");
    ASSERT_EQ(noisy.size(), kSamples);
    ASSERT_EQ(counts.size(), kSamples);
    for (std::size_t k = 0; k < kSamples; ++k) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(noisy[k]), noise[k]) << "level " << level << " sample " << k;
      ASSERT_EQ(constant[k], 980.0) << k;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(zero[k]), 0u) << k;
      ASSERT_EQ(same[k], 980.0) << k;
      ASSERT_EQ(wave[k], smooth(k)) << k;
      ASSERT_EQ(counts[k], ints[k]) << k;
    }
    // Three chunks of 512 doubles each in the file (the partial one is stored whole).
    auto stored_bytes = [&](const char* dataset) {
      Id d(H5Dopen2(r.file(), dataset, H5P_DEFAULT));
      return static_cast<double>(H5Dget_storage_size(d));
    };
    const double raw = 3.0 * kSmallBlock * sizeof(double);
    if (level == 0) {
      EXPECT_EQ(stored_bytes("/g/constant"), raw);
    } else {
      EXPECT_LT(stored_bytes("/g/constant"), 0.02 * raw) << level;
      EXPECT_EQ(stored_bytes("/g/same_constant"), stored_bytes("/g/constant")) << level;
      EXPECT_LT(stored_bytes("/g/zero"), 0.02 * raw) << level;
      EXPECT_LT(stored_bytes("/g/smooth"), 0.8 * raw) << level;
      EXPECT_LT(stored_bytes("/g/noise"), 1.01 * raw) << level;  // stored, a few header bytes
    }
  }
}

TEST(RunLog, StatusIsTheLastRootAttributeWritten) {
  const auto path = test_file("log_status_last.h5");
  write_round_trip(path);
  const std::vector<std::string> order = Reader(path).root_attributes_in_creation_order();
  ASSERT_GE(order.size(), 2u);
  EXPECT_EQ(order[order.size() - 2], "message");
  EXPECT_EQ(order.back(), "status");
}

TEST(RunLog, DatasetsAreChunkedCompressedExtendibleInA18File) {
  const auto path = test_file("log_layout.h5");
  write_round_trip(path);
  Reader r(path);
  Id dataset(H5Dopen2(r.file(), "/plant/h_m", H5P_DEFAULT));
  Id create(H5Dget_create_plist(dataset));
  hsize_t chunk = 0;
  ASSERT_EQ(H5Pget_layout(create), H5D_CHUNKED);
  H5Pget_chunk(create, 1, &chunk);
  EXPECT_EQ(chunk, kBlock);
  std::vector<H5Z_filter_t> filters;
  for (int i = 0; i < H5Pget_nfilters(create); ++i) {
    unsigned flags = 0;
    std::size_t n = 0;
    filters.push_back(H5Pget_filter2(create, static_cast<unsigned>(i), &flags, &n, nullptr, 0,
                                     nullptr, nullptr));
  }
  EXPECT_EQ(filters, (std::vector<H5Z_filter_t>{H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE}));
  Id space(H5Dget_space(dataset));
  hsize_t max_size = 0;
  H5Sget_simple_extent_dims(space, nullptr, &max_size);
  EXPECT_EQ(max_size, H5S_UNLIMITED);

  // Superblock 0..2 opens in HDF5 1.8 (MATLAB before R2021b); 3 would need 1.10.
  H5F_info2_t info;
  ASSERT_GE(H5Fget_info2(r.file(), &info), 0);
  EXPECT_LE(info.super.version, 2u);
}

TEST(RunLog, SameRunWritesTheSameBytes) {
  const auto a = test_file("log_bytes_a.h5");
  const auto b = test_file("log_bytes_b.h5");
  write_round_trip(a);
  write_round_trip(b);
  auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(a), bytes(b));
}

TEST(RunLog, UnsetValuesReadAsMissing) {
  const auto path = test_file("log_missing.h5");
  {
    RunLog log(path, LogOptions{.block_samples = 4, .deflate_level = 1});
    LogGroup& g = log.group("/g", 1.0);
    const Channel x = g.add("x", "1");
    const IntChannel n = g.add_int("n", "1");
    for (int k = 0; k < 10; ++k) {
      g.begin_sample(k);
      if (k % 3 == 0) g.set(x, k);
      if (k % 2 == 0) g.set(n, k);
    }
    log.close(RunStatus::completed, "");
  }
  Reader r(path);
  const std::vector<double> x = r.doubles("/g/x");
  const std::vector<std::int32_t> n = r.ints("/g/n");
  ASSERT_EQ(x.size(), 10u);
  ASSERT_EQ(n.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    if (k % 3 == 0) {
      EXPECT_EQ(x[k], k);
    } else {
      EXPECT_TRUE(std::isnan(x[k])) << k;
    }
    EXPECT_EQ(n[k], k % 2 == 0 ? k : std::numeric_limits<std::int32_t>::min()) << k;
  }
}

TEST(RunLog, ExceptionUnwindingClosesAReadableFailedFile) {
  const auto path = test_file("log_exception.h5");
  try {
    RunLog log(path, LogOptions{.block_samples = 16, .deflate_level = 4});
    LogGroup& g = log.group("/plant", 100.0);
    const Channel h = g.add("h_m", "m");
    for (int k = 0; k < 37; ++k) {
      g.begin_sample(k * 0.01);
      g.set(h, 100.0 + k);
    }
    throw std::runtime_error("solver blew up");
  } catch (const std::runtime_error&) {
  }
  Reader r(path);
  EXPECT_EQ(r.string_attribute("/", "status"), "failed");
  EXPECT_EQ(r.string_attribute("/", "message"), "log closed without a status");
  const std::vector<double> h = r.doubles("/plant/h_m");
  ASSERT_EQ(h.size(), 37u);  // the partial block was flushed too
  EXPECT_EQ(h.back(), 136.0);
}

TEST(RunLog, DivergedAndInterruptedRunsSaySo) {
  for (RunStatus status : {RunStatus::diverged, RunStatus::interrupted, RunStatus::failed}) {
    const auto path = test_file("log_" + std::string(to_string(status)) + ".h5");
    {
      RunLog log(path);
      LogGroup& g = log.group("/plant", 100.0);
      const Channel h = g.add("h_m", "m");
      g.begin_sample(0.0);
      g.set(h, 1.0);
      log.event(0.0, "stop", "why it stopped");
      log.close(status, "alpha exceeded 40 deg");
      EXPECT_FALSE(log.is_open());
    }
    Reader r(path);
    EXPECT_EQ(r.string_attribute("/", "status"), to_string(status));
    EXPECT_EQ(r.string_attribute("/", "message"), "alpha exceeded 40 deg");
    EXPECT_EQ(r.doubles("/plant/h_m"), std::vector<double>{1.0});
  }
}

TEST(RunLog, ManyEventsSpanSeveralWrites) {
  const auto path = test_file("log_events.h5");
  constexpr int kEvents = 600;  // more than one event block
  {
    RunLog log(path);
    for (int k = 0; k < kEvents; ++k) log.event(k * 0.5, "tick", "event " + std::to_string(k));
    log.close(RunStatus::completed, "");
  }
  Reader r(path);
  const std::vector<double> time = r.doubles("/events/time_s");
  const std::vector<std::string> kind = r.strings("/events/kind");
  const std::vector<std::string> text = r.strings("/events/text");
  ASSERT_EQ(time.size(), static_cast<std::size_t>(kEvents));
  ASSERT_EQ(kind.size(), time.size());
  ASSERT_EQ(text.size(), time.size());
  for (int k = 0; k < kEvents; ++k) {
    EXPECT_EQ(time[k], k * 0.5);
    EXPECT_EQ(kind[k], "tick");
    EXPECT_EQ(text[k], "event " + std::to_string(k));
  }
}

TEST(RunLog, EmptyRunHasEmptyDatasets) {
  const auto path = test_file("log_empty.h5");
  {
    RunLog log(path);
    log.group("/plant", 100.0).add("h_m", "m");
    log.close(RunStatus::failed, "trim did not converge");
  }
  Reader r(path);
  EXPECT_EQ(r.length("/plant/h_m"), 0u);
  EXPECT_EQ(r.length("/plant/time_s"), 0u);
  EXPECT_EQ(r.length("/events/text"), 0u);
  EXPECT_EQ(r.string_attribute("/", "status"), "failed");
}

TEST(RunLog, AttributesCanBeOverwritten) {
  const auto path = test_file("log_overwrite.h5");
  {
    RunLog log(path);
    log.set_attribute("scenario", "first");
    log.set_attribute("scenario", "second, longer text");
    LogGroup& g = log.group("/plant", 100.0);
    const Channel h = g.add("h_m", "m");
    g.set_attribute(h, "units", "ft");
    g.set_attribute("note", 3);
    log.close(RunStatus::completed, "");
  }
  Reader r(path);
  EXPECT_EQ(r.string_attribute("/", "scenario"), "second, longer text");
  EXPECT_EQ(r.string_attribute("/plant/h_m", "units"), "ft");
  EXPECT_EQ(r.number_attribute<std::int64_t>("/plant", "note", H5T_NATIVE_INT64), 3);
}

TEST(RunLog, MisuseIsALogError) {
  RunLog log(test_file("log_misuse.h5"));
  LogGroup& plant = log.group("/plant", 100.0);
  LogGroup& control = log.group("/control", 10.0);
  EXPECT_EQ(&log.group("/plant", 100.0), &plant);
  EXPECT_THROW(log.group("/plant", 50.0), LogError);
  EXPECT_THROW(log.group("plant", 100.0), LogError);
  EXPECT_THROW(log.group("/x", 0.0), LogError);
  const Channel h = plant.add("h_m", "m");
  const Channel v = control.add("V_ref_mps", "m/s");
  EXPECT_THROW(plant.add("", "m"), LogError);
  EXPECT_THROW(plant.set(h, 1.0), LogError);  // before begin_sample
  plant.begin_sample(0.0);
  EXPECT_THROW(plant.set(v, 1.0), LogError);       // another group's channel
  EXPECT_THROW(plant.set(Channel{}, 1.0), LogError);  // a default handle
  EXPECT_THROW(plant.add("late", "m"), LogError);  // after the first sample
  EXPECT_THROW(plant.begin_sample(0.0), LogError);  // time must increase
  EXPECT_THROW(plant.begin_sample(std::nan("")), LogError);
  EXPECT_THROW(log.set_attribute("status", "completed"), LogError);
  EXPECT_THROW(log.set_attribute("message", "x"), LogError);
  log.close(RunStatus::completed, "");
  EXPECT_THROW(log.close(RunStatus::completed, ""), LogError);
  EXPECT_THROW(log.event(1.0, "late", ""), LogError);
  EXPECT_THROW(plant.set_attribute("x", 1.0), LogError);
}

TEST(RunLog, HdfFailuresNameTheObject) {
  RunLog log(test_file("log_hdf_failure.h5"));
  LogGroup& plant = log.group("/plant", 100.0);
  plant.add("h_m", "m");
  try {
    plant.add("h_m", "m");  // a second dataset with the same name
    FAIL() << "expected a LogError";
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find("/plant/h_m"), std::string::npos) << e.what();
  }
  log.close(RunStatus::completed, "");
  const std::string missing_dir = test_file("no/such/dir/run.h5").string();
  try {
    RunLog bad(missing_dir);
    FAIL() << "expected a LogError";
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find(missing_dir), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace b747::app
