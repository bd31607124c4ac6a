// The identification cache: a hit returns the stored doubles bit for bit, anything else is a
// miss (another key, a foreign or truncated file, a disabled cache), writes are atomic renames.
#include "app/identification_cache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cstring>
#include <random>
#include <vector>

namespace b747::app {
namespace {

class CacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("b747sim_cache_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static IdentificationData data() {
    std::mt19937_64 engine(7);
    IdentificationData d{Eigen::MatrixXd(4, 1020), Eigen::MatrixXd(7, 1020)};
    for (Eigen::Index i = 0; i < d.u.size(); ++i) d.u.data()[i] = static_cast<double>(engine()) * 0x1p-64 - 0.5;
    for (Eigen::Index i = 0; i < d.y.size(); ++i) d.y.data()[i] = static_cast<double>(engine()) * 0x1p-60;
    return d;
  }

  std::filesystem::path only_file() const {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir_)) files.push_back(e.path());
    EXPECT_EQ(files.size(), 1u);
    return files.at(0);
  }

  std::filesystem::path dir_;
};

TEST_F(CacheTest, StoredSetComesBackBitForBit) {
  const IdentificationCache cache(dir_);
  const IdentificationData d = data();
  EXPECT_FALSE(cache.load("key").has_value());
  ASSERT_TRUE(cache.store("key", d));
  const auto hit = cache.load("key");
  ASSERT_TRUE(hit.has_value());
  ASSERT_EQ(hit->u.rows(), 4);
  ASSERT_EQ(hit->y.cols(), 1020);
  EXPECT_EQ(std::memcmp(hit->u.data(), d.u.data(), sizeof(double) * static_cast<std::size_t>(d.u.size())), 0);
  EXPECT_EQ(std::memcmp(hit->y.data(), d.y.data(), sizeof(double) * static_cast<std::size_t>(d.y.size())), 0);
  // no temporary file is left behind
  EXPECT_EQ(only_file().extension(), ".bin");
}

TEST_F(CacheTest, StoredFactorComesBackBitForBit) {
  const IdentificationCache cache(dir_);
  const Eigen::MatrixXd factor = data().y.leftCols(7);  // any square matrix
  EXPECT_FALSE(cache.load_factor("factor").has_value());
  ASSERT_TRUE(cache.store_factor("factor", factor));
  const auto hit = cache.load_factor("factor");
  ASSERT_TRUE(hit.has_value());
  ASSERT_EQ(hit->rows(), 7);
  ASSERT_EQ(hit->cols(), 7);
  EXPECT_EQ(std::memcmp(hit->data(), factor.data(), sizeof(double) * 49), 0);
  // a data set is not a factor, nor a factor a data set, whatever their shapes: a square data
  // set stored under the factor's key replaces it, and is then no factor
  ASSERT_TRUE(cache.store("data", data()));
  EXPECT_FALSE(cache.load_factor("data").has_value());
  EXPECT_FALSE(cache.load("factor").has_value());
  ASSERT_TRUE(cache.store("factor", IdentificationData{factor, factor}));
  EXPECT_FALSE(cache.load_factor("factor").has_value());
  EXPECT_TRUE(cache.load("factor").has_value());
}

TEST_F(CacheTest, AnotherKeyIsAMissEvenInTheSameFile) {
  const IdentificationCache cache(dir_);
  ASSERT_TRUE(cache.store("key one", data()));
  EXPECT_FALSE(cache.load("key two").has_value());
  // a file under the right name holding another key (a hash collision) is a miss, too
  const std::filesystem::path file = only_file();
  const IdentificationCache other(dir_);
  ASSERT_TRUE(other.store("key two", data()));
  for (const auto& e : std::filesystem::directory_iterator(dir_))
    if (e.path() != file) std::filesystem::rename(e.path(), file);
  EXPECT_FALSE(cache.load("key one").has_value());
}

TEST_F(CacheTest, TruncatedOrForeignFileIsAMiss) {
  const IdentificationCache cache(dir_);
  ASSERT_TRUE(cache.store("key", data()));
  const std::filesystem::path file = only_file();
  std::filesystem::resize_file(file, std::filesystem::file_size(file) - 8);
  EXPECT_FALSE(cache.load("key").has_value());
  std::ofstream(file, std::ios::binary | std::ios::trunc) << "not a cache file";
  EXPECT_FALSE(cache.load("key").has_value());
}

TEST_F(CacheTest, DisabledCacheStoresNothing) {
  const IdentificationCache cache{std::filesystem::path()};
  EXPECT_FALSE(cache.enabled());
  EXPECT_FALSE(cache.store("key", data()));
  EXPECT_FALSE(cache.load("key").has_value());
}

TEST_F(CacheTest, UnwritableDirectoryIsNotAnError) {
  const IdentificationCache cache(std::filesystem::path("/proc/b747sim-no-such-dir"));
  EXPECT_FALSE(cache.store("key", data()));
  EXPECT_FALSE(cache.load("key").has_value());
}

}  // namespace
}  // namespace b747::app
