// Internal to io/netcdf_*.cpp: a thin RAII wrapper of the netCDF C API (Debian's libnetcdf) and
// the frame of the dataset (dimensions, ω rows) that the body, drift and member variables share.
#pragma once

#include "bem/results.hpp"
#include "mesher/errors.hpp"

#include <netcdf.h>

#include <complex>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace tethys::io {
struct NetCdfMembers;
}

namespace tethys::io::netcdf {

inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// An open NetCDF-4 file; closes it on destruction. Every library error becomes runtime_error.
class NcFile final {
 public:
  explicit NcFile(const std::filesystem::path& path) : path_(path.string()) {
    const int status = nc_create(path_.c_str(), NC_NETCDF4 | NC_CLOBBER, &id_);
    if (status != NC_NOERR) {
      id_ = -1;
      throw InputError("cannot create " + path_ + ": " + nc_strerror(status));
    }
  }
  ~NcFile() {
    if (id_ >= 0) nc_close(id_);
  }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  void close() {
    const int status = nc_close(id_);
    id_ = -1;
    check(status, "closing the file");
  }

  int dimension(const char* name, std::size_t length) {
    int dim = -1;
    check(nc_def_dim(id_, name, length, &dim), std::string("defining dimension ") + name);
    return dim;
  }

  /// A double variable over `dims` (empty = scalar), NaN as _FillValue (as xarray writes floats)
  /// unless `fill` is false (index coordinates, which CF says have no missing values).
  int doubles(const char* name, const std::vector<int>& dims, const std::vector<double>& values, bool fill = true) {
    const int var = define(name, NC_DOUBLE, dims);
    if (fill) check(nc_def_var_fill(id_, var, 0, &nan), std::string("setting the fill value of ") + name);
    check(nc_put_var_double(id_, var, values.data()), std::string("writing ") + name);
    return var;
  }

  /// A 32-bit integer variable over `dims` (index coordinates such as member ids; no fill value).
  int ints(const char* name, const std::vector<int>& dims, const std::vector<int>& values) {
    const int var = define(name, NC_INT, dims);
    check(nc_put_var_int(id_, var, values.data()), std::string("writing ") + name);
    return var;
  }

  /// A variable-length string variable over `dims` (empty = scalar), as xarray writes str arrays.
  int strings(const char* name, const std::vector<int>& dims, const std::vector<std::string>& values) {
    const int var = define(name, NC_STRING, dims);
    std::vector<const char*> pointers;
    for (const std::string& v : values) pointers.push_back(v.c_str());
    check(nc_put_var_string(id_, var, pointers.data()), std::string("writing ") + name);
    return var;
  }

  /// Text attribute; var = NC_GLOBAL for the file's.
  void attribute(int var, const char* name, const std::string& text) {
    check(nc_put_att_text(id_, var, name, text.size(), text.c_str()), std::string("writing attribute ") + name);
  }
  void attribute(int var, const char* name, double value) {
    check(nc_put_att_double(id_, var, name, NC_DOUBLE, 1, &value), std::string("writing attribute ") + name);
  }

 private:
  int define(const char* name, nc_type type, const std::vector<int>& dims) {
    int var = -1;
    check(nc_def_var(id_, name, type, static_cast<int>(dims.size()), dims.data(), &var),
          std::string("defining variable ") + name);
    return var;
  }

  void check(int status, const std::string& what) const {
    if (status != NC_NOERR) throw std::runtime_error("writing " + path_ + ": " + what + ": " + nc_strerror(status));
  }

  std::string path_;
  int id_{-1};
};

/// The frame every variable of NAME.nc is laid out in: the ω rows (sorted; a null result is an
/// added-mass limit row, ω = 0 or ∞), the headings and the shared dimension ids.
struct DatasetFrame {
  std::vector<const bem::FrequencyResult*> rows;
  std::size_t headings{0};
  int omega{-1}, wave_direction{-1}, radiating_dof{-1}, influenced_dof{-1}, complex{-1}, space_coordinate{-1};
  bool conjugate{true};          ///< Capytaine's e^{-iωt}: complex values are conjugated
  std::string frequency_coords;  ///< the CF `coordinates` attribute of ω-dependent variables
};

/// Complex values split on a leading `complex` dimension of length 2 (re, im), as Capytaine's
/// separate_complex_values stores them; NaN until set.
class SplitComplex final {
 public:
  SplitComplex(std::size_t count, bool conjugate) : count_(count), conjugate_(conjugate), values_(2 * count, nan) {}
  void set(std::size_t at, std::complex<double> z) {
    if (conjugate_) z = std::conj(z);
    values_[at] = z.real();
    values_[count_ + at] = z.imag();
  }
  [[nodiscard]] const std::vector<double>& values() const { return values_; }

 private:
  std::size_t count_;
  bool conjugate_;
  std::vector<double> values_;
};

/// The member, segment, Morison-form and moment-correction variables (io/netcdf_members.cpp);
/// nothing when `members` holds no group.
void write_member_variables(NcFile& nc, const DatasetFrame& frame, const NetCdfMembers& members);

}  // namespace tethys::io::netcdf
