#include "ilpo/data/hdf5_util.h"

#include <cstring>
#include <mutex>

namespace ilpo::data::h5 {

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = other.id_;
    closer_ = other.closer_;
    other.id_ = -1;
  }
  return *this;
}

bool Handle::close() {
  if (id_ < 0) return true;
  const herr_t status = closer_ ? closer_(id_) : 0;
  id_ = -1;
  return status >= 0;
}

void silence_errors() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

namespace {

Handle checked(hid_t id, Handle::Closer closer, const std::string& what) {
  if (id < 0) throw Error(what);
  return Handle(id, closer);
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Error(what);
}

size_t element_count(hid_t dataset) {
  size_t n = 1;
  for (hsize_t d : dims(dataset)) n *= static_cast<size_t>(d);
  return n;
}

std::string object_name(hid_t id) {
  char buffer[512];
  const ssize_t len = H5Iget_name(id, buffer, sizeof buffer);
  if (len <= 0) return "<unnamed>";
  std::string name(buffer, static_cast<size_t>(len) < sizeof buffer ? len : sizeof buffer - 1);
  return name.size() > 1 && name[0] == '/' ? name.substr(1) : name;
}

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}

template <class T>
void read_all(hid_t dataset, hid_t mem_type, std::vector<T>& out) {
  out.resize(element_count(dataset));
  if (out.empty()) return;
  check(H5Dread(dataset, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
        "cannot read " + object_name(dataset) + " (file truncated or corrupt?)");
}

}  // namespace

Handle open_file_readonly(const std::string& path) {
  silence_errors();
  return checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                 "cannot open as HDF5 (truncated or corrupt file?)");
}

Handle create_file(const std::string& path) {
  silence_errors();
  return checked(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                 "cannot create HDF5 file");
}

Handle create_group(hid_t loc, const std::string& name) {
  return checked(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                 "cannot create group " + name);
}

Handle open_group(hid_t loc, const std::string& name) {
  return checked(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose, "cannot open group " + name);
}

Handle open_dataset(hid_t loc, const std::string& name) {
  return checked(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, "cannot open dataset " + name);
}

bool link_exists(hid_t loc, const std::string& name) {
  return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0;
}

H5I_type_t object_kind(hid_t loc, const std::string& name) {
  const hid_t id = H5Oopen(loc, name.c_str(), H5P_DEFAULT);
  if (id < 0) return H5I_BADID;
  const H5I_type_t kind = H5Iget_type(id);
  H5Oclose(id);
  return kind;
}

std::vector<std::string> link_names(hid_t group) {
  std::vector<std::string> names;
  check(H5Literate(group, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect_name, &names),
        "cannot list the links of " + object_name(group));
  return names;
}

std::string TypeInfo::describe() const {
  const std::string bits = std::to_string(8 * size);
  switch (type_class) {
    case H5T_FLOAT:
      return "float" + bits;
    case H5T_INTEGER:
      return (is_signed ? "int" : "uint") + bits;
    case H5T_ENUM:
      return std::string("enum(") + (is_signed ? "int" : "uint") + bits + ")";
    case H5T_STRING:
      return "string";
    case H5T_COMPOUND:
      return "compound";
    case H5T_BITFIELD:
      return "bitfield" + bits;
    case H5T_VLEN:
      return "variable-length sequences";
    default:
      return "HDF5 type class " + std::to_string(static_cast<int>(type_class));
  }
}

TypeInfo type_info(hid_t dataset) {
  Handle type = checked(H5Dget_type(dataset), H5Tclose, "cannot read the type of a dataset");
  TypeInfo info;
  info.type_class = H5Tget_class(type.get());
  info.size = H5Tget_size(type.get());
  if (info.type_class == H5T_INTEGER) {
    info.is_signed = H5Tget_sign(type.get()) == H5T_SGN_2;
  } else if (info.type_class == H5T_ENUM) {
    Handle base = checked(H5Tget_super(type.get()), H5Tclose, "cannot read an enum's base type");
    info.is_signed = H5Tget_sign(base.get()) == H5T_SGN_2;
  }
  return info;
}

std::vector<hsize_t> dims(hid_t dataset) {
  Handle space = checked(H5Dget_space(dataset), H5Sclose, "cannot read the shape of a dataset");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) throw Error("cannot read the shape of " + object_name(dataset));
  std::vector<hsize_t> result(static_cast<size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), result.data(), nullptr);
  return result;
}

std::vector<float> read_floats(hid_t dataset) {
  std::vector<float> out;
  read_all(dataset, H5T_NATIVE_FLOAT, out);
  return out;
}

std::vector<double> read_doubles(hid_t dataset) {
  std::vector<double> out;
  read_all(dataset, H5T_NATIVE_DOUBLE, out);
  return out;
}

std::vector<uint8_t> read_uint8(hid_t dataset) {
  const TypeInfo info = type_info(dataset);
  if (info.type_class != H5T_INTEGER || info.size != 1)
    throw Error(object_name(dataset) + " has type " + info.describe() + ", expected uint8");
  std::vector<uint8_t> out;
  read_all(dataset, info.is_signed ? H5T_NATIVE_INT8 : H5T_NATIVE_UINT8, out);
  return out;
}

std::vector<int64_t> read_integers(hid_t dataset) {
  const TypeInfo info = type_info(dataset);
  if (info.type_class != H5T_INTEGER && info.type_class != H5T_ENUM)
    throw Error(object_name(dataset) + " has type " + info.describe() + ", expected integers");
  // Read in the native form of the file's own type (HDF5 does not convert enums to integers),
  // then widen each raw value.
  Handle file_type = checked(H5Dget_type(dataset), H5Tclose, "cannot read a dataset's type");
  Handle native = checked(H5Tget_native_type(file_type.get(), H5T_DIR_ASCEND), H5Tclose,
                          "no native type for " + object_name(dataset));
  const size_t size = H5Tget_size(native.get());
  if (size != 1 && size != 2 && size != 4 && size != 8)
    throw Error(object_name(dataset) + " has " + std::to_string(size) + "-byte integers");
  const size_t n = element_count(dataset);
  std::vector<unsigned char> raw(n * size);
  if (n > 0)
    check(H5Dread(dataset, native.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()),
          "cannot read " + object_name(dataset) + " (file truncated or corrupt?)");
  std::vector<int64_t> out(n);
  for (size_t i = 0; i < n; ++i) {
    const unsigned char* p = raw.data() + i * size;
    if (info.is_signed) {
      if (size == 1) out[i] = static_cast<int8_t>(*p);
      if (size == 2) {
        int16_t v;
        std::memcpy(&v, p, 2);
        out[i] = v;
      }
      if (size == 4) {
        int32_t v;
        std::memcpy(&v, p, 4);
        out[i] = v;
      }
      if (size == 8) {
        int64_t v;
        std::memcpy(&v, p, 8);
        out[i] = v;
      }
    } else {
      if (size == 1) out[i] = *p;
      if (size == 2) {
        uint16_t v;
        std::memcpy(&v, p, 2);
        out[i] = v;
      }
      if (size == 4) {
        uint32_t v;
        std::memcpy(&v, p, 4);
        out[i] = v;
      }
      if (size == 8) {
        uint64_t v;
        std::memcpy(&v, p, 8);
        out[i] = v > static_cast<uint64_t>(INT64_MAX) ? -1 : static_cast<int64_t>(v);
      }
    }
  }
  return out;
}

void write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                   const std::vector<hsize_t>& shape, const void* data,
                   const DatasetLayout& layout) {
  Handle space = checked(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr),
                         H5Sclose, "cannot create the dataspace of " + name);
  Handle dcpl = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "cannot create a property list");
  if (!layout.chunk.empty()) {
    check(H5Pset_chunk(dcpl.get(), static_cast<int>(layout.chunk.size()), layout.chunk.data()),
          "cannot set the chunk shape of " + name);
    if (layout.deflate > 0) {
      if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0)
        throw Error("this HDF5 library has no deflate (gzip) filter");
      check(H5Pset_deflate(dcpl.get(), static_cast<unsigned>(layout.deflate)),
            "cannot enable compression for " + name);
    }
  }
  Handle dataset = checked(
      H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
      H5Dclose, "cannot create dataset " + name);
  check(H5Dwrite(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
        "cannot write dataset " + name + " (disk full?)");
  if (!dataset.close()) throw Error("cannot close dataset " + name + " (disk full?)");
}

void write_int64_attribute(hid_t loc, const std::string& name, int64_t value) {
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, "cannot create a scalar dataspace");
  Handle attr =
      checked(H5Acreate2(loc, name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose, "cannot create attribute " + name);
  check(H5Awrite(attr.get(), H5T_NATIVE_INT64, &value), "cannot write attribute " + name);
}

bool read_int64_attribute(hid_t loc, const std::string& name, int64_t& value) {
  if (H5Aexists(loc, name.c_str()) <= 0) return false;
  Handle attr =
      checked(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose, "cannot open attribute " + name);
  Handle type = checked(H5Aget_type(attr.get()), H5Tclose, "cannot read attribute " + name);
  Handle space = checked(H5Aget_space(attr.get()), H5Sclose, "cannot read attribute " + name);
  if (H5Tget_class(type.get()) != H5T_INTEGER || H5Sget_simple_extent_npoints(space.get()) != 1)
    throw Error("attribute " + name + " of " + object_name(loc) + " is not a single integer");
  check(H5Aread(attr.get(), H5T_NATIVE_INT64, &value), "cannot read attribute " + name);
  return true;
}

Handle make_bool_type() {
  Handle type = checked(H5Tenum_create(H5T_NATIVE_INT8), H5Tclose, "cannot create the bool type");
  const int8_t no = 0, yes = 1;
  check(H5Tenum_insert(type.get(), "FALSE", &no), "cannot create the bool type");
  check(H5Tenum_insert(type.get(), "TRUE", &yes), "cannot create the bool type");
  return type;
}

}  // namespace ilpo::data::h5
