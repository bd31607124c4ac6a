#include "linearization_file.h"

#include <array>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "app/version.h"
#include "h5_attributes.h"
#include "h5_file.h"
#include "h5_handle.h"

namespace b747::app {
namespace {

constexpr std::int64_t kLinearizationFormatVersion = 1;

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Strings = std::vector<std::string>;

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

// The unit a name carries: a suffix (`_radps`, `_mps`, `_rad`, `_m`) or, for a servo position or
// command, the control's kind (surfaces rad, engines EPR, the gear a 0..1 fraction).
std::string unit_of(std::string_view name) {
  for (std::string_view tail : {"_position", "_command"}) {
    if (!ends_with(name, tail)) continue;
    const auto control = aircraft::control_from_name(name.substr(0, name.size() - tail.size()));
    if (!control) break;
    if (aircraft::is_surface(*control)) return "rad";
    return aircraft::is_engine(*control) ? "1 (EPR)" : "1 (0 up, 1 down)";
  }
  constexpr std::array<std::pair<std::string_view, std::string_view>, 4> kSuffixes{
      {{"_radps", "rad/s"}, {"_mps", "m/s"}, {"_rad", "rad"}, {"_m", "m"}}};
  for (const auto& [tail, unit] : kSuffixes)
    if (ends_with(name, tail)) return std::string(unit);
  throw std::logic_error("linearization file: no unit for '" + std::string(name) + "'");
}

Strings units_of(const Strings& names) {
  Strings units;
  for (const std::string& n : names) units.push_back(unit_of(n));
  return units;
}

// The trim in the linearisation's state order: [u v w p q r phi theta psi x_north y_east h],
// then the servo positions (aircraft/linearize.h).
std::vector<double> linear_state(const aircraft::State& x) {
  using namespace aircraft;
  const EulerAngles e = euler_from_quaternion(quaternion_of(x.data()));
  std::vector<double> z{x[kU], x[kV], x[kW], x[kP], x[kQ], x[kR], e.phi_rad, e.theta_rad,
                        e.psi_rad, x[kXNorth], x[kYEast], -x[kZDown]};
  for (Control c : all_controls()) z.push_back(x[servo_state(c)]);
  return z;
}

h5::Dataset create_dataset(hid_t parent, const std::string& path, hid_t type, const h5::Dataspace& space) {
  const h5::PropertyList create = h5::untimed_creation(H5P_DATASET_CREATE, path);
  return h5::Dataset(H5Dcreate2(parent, path.c_str(), type, space.get(), H5P_DEFAULT, create.get(), H5P_DEFAULT),
                     "dataset create", path);
}

void write_doubles(hid_t file, const std::string& path, const std::vector<hsize_t>& dims, const double* values,
                   std::initializer_list<std::pair<const char*, AttributeValue>> attributes) {
  const h5::Dataspace space =
      dims.empty() ? h5::Dataspace(H5Screate(H5S_SCALAR), "scalar dataspace", path)
                   : h5::Dataspace(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                                   "dataspace", path);
  const h5::Dataset dataset = create_dataset(file, path, H5T_IEEE_F64LE, space);
  h5::check(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values), "dataset write", path);
  for (const auto& [key, value] : attributes) h5::write_attribute(dataset.get(), path, key, value);
}

// rows and columns name the vectors ("state", "input", "output"); a derivative row is per second.
void write_matrix(hid_t file, const std::string& path, const Eigen::MatrixXd& m, const char* rows,
                  const char* columns, bool rows_are_rates, const char* meaning) {
  const RowMajor c_order = m;  // HDF5 and numpy read row after row
  const std::vector<hsize_t> dims{static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())};
  const std::string units = path.substr(1) + "[i, j] in " + rows + "_units[i]" + (rows_are_rates ? "/s" : "") +
                            " per " + columns + "_units[j]";
  write_doubles(file, path, dims, c_order.data(),
                {{"description", meaning},
                 {"rows", std::string(rows) + "_names"},
                 {"columns", std::string(columns) + "_names"},
                 {"units", units}});
}

void write_strings(hid_t file, const std::string& path, const Strings& strings, const char* description) {
  const h5::Datatype type = h5::vlen_utf8_string();
  const hsize_t n = strings.size();
  const h5::Dataspace space(H5Screate_simple(1, &n, nullptr), "dataspace", path);
  const h5::Dataset dataset = create_dataset(file, path, type.get(), space);
  std::vector<const char*> texts;
  for (const std::string& s : strings) texts.push_back(s.c_str());
  h5::check(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()), "dataset write", path);
  h5::write_attribute(dataset.get(), path, "description", description);
}

void write_modes(hid_t file, const ModeTable& m) {
  const std::string path = "/modes";
  const h5::PropertyList create = h5::untimed_creation(H5P_GROUP_CREATE, path);
  const h5::Group group(H5Gcreate2(file, path.c_str(), H5P_DEFAULT, create.get(), H5P_DEFAULT), "group create", path);
  h5::write_attribute(group.get(), path, "description",
                      "modes of the bare airframe: eigenvalues of the [u v w p q r phi theta] block of A, "
                      "named by their eigenvectors (aircraft/linearize.h); NaN: no root of that kind");
  struct Scalar {
    const char* name;
    double value;
    const char* units;
    const char* description;
  };
  const Scalar scalars[] = {
      {"short_period_wn_radps", m.short_period_wn_radps, "rad/s", "short-period natural frequency |lambda|"},
      {"short_period_zeta", m.short_period_zeta, "1", "short-period damping ratio -Re(lambda)/|lambda|"},
      {"phugoid_wn_radps", m.phugoid_wn_radps, "rad/s", "phugoid natural frequency |lambda|"},
      {"phugoid_zeta", m.phugoid_zeta, "1", "phugoid damping ratio -Re(lambda)/|lambda|"},
      {"dutch_roll_wn_radps", m.dutch_roll_wn_radps, "rad/s", "Dutch-roll natural frequency |lambda|"},
      {"dutch_roll_zeta", m.dutch_roll_zeta, "1", "Dutch-roll damping ratio -Re(lambda)/|lambda|"},
      {"roll_tau_s", m.roll_tau_s, "s", "roll-subsidence time constant -1/lambda"},
      {"spiral_tau_s", m.spiral_tau_s, "s", "spiral time constant -1/lambda (negative: divergent)"},
  };
  for (const Scalar& s : scalars)
    write_doubles(file, path + "/" + s.name, {}, &s.value, {{"units", s.units}, {"description", s.description}});
}

}  // namespace

void write_linearization(const std::string& path, const Linearization& r) {
  const aircraft::LinearModel& lin = r.lin;
  h5::File file = h5::create_reproducible_file(path);
  const hid_t root = file.get();
  h5::write_attribute(root, "/", "version", version());
  h5::write_attribute(root, "/", "git_commit", git_commit());
  h5::write_attribute(root, "/", "linearization_format_version", kLinearizationFormatVersion);
  h5::write_attribute(root, "/", "scenario", r.resolved_yaml);
  h5::write_attribute(root, "/", "scenario_name", r.scenario_name);
  h5::write_attribute(root, "/", "description",
                      "x' = A x + B u, y = C x + D u in deviations from the trim /x0, /u0; central "
                      "differences (aircraft/linearize.h)");
  h5::write_attribute(root, "/", "trim_residual_norm", r.trim_residual_norm);
  h5::write_attribute(root, "/", "trim_iterations", r.trim_iterations);
  h5::write_attribute(root, "/", "max_step_disagreement", lin.max_step_disagreement);

  write_matrix(root, "/A", lin.A, "state", "state", true, "state matrix: d(state_i)/dt per unit state_j");
  write_matrix(root, "/B", lin.B, "state", "input", true, "input matrix: d(state_i)/dt per unit input_j");
  write_matrix(root, "/C", lin.C, "output", "state", false, "output matrix: output_i per unit state_j");
  write_matrix(root, "/D", lin.D, "output", "input", false, "feedthrough: output_i per unit input_j");
  write_strings(root, "/state_names", lin.state_names, "rigid body, then the 30 servo positions (Table A1 order)");
  write_strings(root, "/input_names", lin.input_names, "the 30 servo commands (Table A1 order)");
  write_strings(root, "/output_names", lin.output_names, "the paper's Table 2 outputs, noise-free");
  write_strings(root, "/state_units", units_of(lin.state_names), "unit of each state");
  write_strings(root, "/input_units", units_of(lin.input_names), "unit of each input");
  write_strings(root, "/output_units", units_of(lin.output_names), "unit of each output");

  const std::vector<double> x0 = linear_state(r.x0);
  if (x0.size() != lin.state_names.size()) throw std::logic_error("linearization file: state size mismatch");
  write_doubles(root, "/x0", {x0.size()}, x0.data(),
                {{"description", "the trim state the deviations are taken from"}, {"units", "state_units"}});
  write_doubles(root, "/u0", {r.u0.values.size()}, r.u0.values.data(),
                {{"description", "the trim commands the deviations are taken from"}, {"units", "input_units"}});
  write_modes(root, r.modes);
  file.close(path);
}

}  // namespace b747::app
