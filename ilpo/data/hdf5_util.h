#pragma once
/// Small RAII wrappers over the HDF5 C API, used only inside ilpo/data.
///
/// Every helper that fails throws `h5::Error` with a message that names the object and the
/// operation but not the file; the dataset reader and writer catch it and prefix the file path,
/// so users see one line. The HDF5 library's own error-stack printing is switched off by
/// `silence_errors()`.

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ilpo::data::h5 {

/// A failed HDF5 call; the message names the object and what was attempted.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Owns one HDF5 identifier and closes it with the matching H5*close function. Move-only.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Closes now; returns false when the close call failed (e.g. the final flush of a file).
  bool close();
  void reset() { close(); }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

/// Switches off HDF5's automatic printing of its error stack (process-wide, idempotent).
void silence_errors();

Handle open_file_readonly(const std::string& path);
/// Creates a new file; fails if it exists.
Handle create_file(const std::string& path);
Handle create_group(hid_t loc, const std::string& name);
Handle open_group(hid_t loc, const std::string& name);
Handle open_dataset(hid_t loc, const std::string& name);

/// True when `name` is a direct link of `loc`.
bool link_exists(hid_t loc, const std::string& name);
/// Kind of the object an existing link points to (H5I_GROUP, H5I_DATASET, ...); H5I_BADID when
/// it cannot be opened.
H5I_type_t object_kind(hid_t loc, const std::string& name);
/// Names of the direct links of a group.
std::vector<std::string> link_names(hid_t group);

/// What a dataset's element type is, enough to decide whether and how to read it.
struct TypeInfo {
  H5T_class_t type_class = H5T_NO_CLASS;  ///< for enums: H5T_ENUM (see base_*)
  size_t size = 0;                        ///< bytes per element
  bool is_signed = false;                 ///< integers and enums: signedness of the base type
  std::string describe() const;           ///< e.g. "float64", "int8", "enum(int8)", "string"
};
TypeInfo type_info(hid_t dataset);
std::vector<hsize_t> dims(hid_t dataset);

/// Reads all elements converted to float / double (HDF5 converts from any float or integer type).
std::vector<float> read_floats(hid_t dataset);
std::vector<double> read_doubles(hid_t dataset);
/// Reads all elements as raw 8-bit unsigned integers (the type must be a 1-byte integer).
std::vector<uint8_t> read_uint8(hid_t dataset);
/// Reads an integer or enum dataset of any width and signedness; enums yield their raw values.
std::vector<int64_t> read_integers(hid_t dataset);

/// Options for a new dataset: empty `chunk` means contiguous storage; `deflate` 0 means none.
struct DatasetLayout {
  std::vector<hsize_t> chunk;
  int deflate = 0;
};
/// Creates dataset `name` under `loc` with the given file type and writes `data` (mem_type).
void write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                   const std::vector<hsize_t>& shape, const void* data,
                   const DatasetLayout& layout = {});
/// Writes a scalar int64 attribute on `loc`.
void write_int64_attribute(hid_t loc, const std::string& name, int64_t value);
/// Reads a scalar integer attribute if present.
bool read_int64_attribute(hid_t loc, const std::string& name, int64_t& value);

/// The type h5py uses for numpy bool: an enum over int8 with FALSE = 0, TRUE = 1.
Handle make_bool_type();

}  // namespace ilpo::data::h5
