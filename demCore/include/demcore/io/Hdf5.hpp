#pragma once
// Hdf5: demCore's one RAII layer over the HDF5 C API (library demcore::hdf5,
// used by the engine and by the calibration commands): owned identifiers,
// HDF5's own diagnostics silenced while a call runs (failures become one
// exception each), the check that a dataset's stored bytes hold what its
// header claims, one dataset writer. On top of these: the engine's files
// (here: 1-D and N x 3 datasets of float64/int64/int32/int8, string
// datasets, scalar attributes; errors throw IoError with the file and
// object name) and Hdf5File.hpp (a whole file addressed by paths, for the
// calibration; errors throw std::runtime_error).
#include "demcore/core/Vec3.hpp"
#include <hdf5.h>
#include <cstdint>
#include <string>
#include <vector>

namespace demcore::h5
{

//- An owned HDF5 identifier (file, group, dataset, ...)
class Handle
{
public:
    Handle() = default;
    explicit Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
    Handle& operator=(Handle&& o) noexcept { reset(); id_ = o.id_; close_ = o.close_; o.id_ = -1; return *this; }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }
    void reset() { if (id_ >= 0 && close_) close_(id_); id_ = -1; }
    hid_t id() const { return id_; }
    operator hid_t() const { return id_; }
private:
    hid_t id_ = -1;
    herr_t (*close_)(hid_t) = nullptr;
};

//- Own id, closed with the function its kind needs (file, group, dataset,
//  dataspace, datatype, attribute, property list); an id < 0 stays invalid
Handle adopt(hid_t id);

//- While alive, HDF5 prints no diagnostics (every call is checked instead);
//  the previous setting comes back afterwards
class Quiet
{
public:
    Quiet();
    ~Quiet();
    Quiet(const Quiet&) = delete;
    Quiet& operator=(const Quiet&) = delete;
private:
    H5E_auto2_t func_;
    void* data_;
};

//- Whether the bytes stored for dataset ds can hold nValues of its type
//  (contiguous and compact data exactly; chunked, possibly compressed data
//  within 1000 times the file's size). A damaged header (a flipped bit) can
//  claim any shape: checked before a read allocates
bool storageHolds(hid_t ds, double nValues);

//- Create dataset name in loc (file type fileType, shape dims; with
//  intermediateGroups, missing groups on its path too) and write data (memory
//  type memType) unless it is empty; false on any failure (the caller names
//  it)
bool writeDataset(hid_t loc, const std::string& name, hid_t fileType, hid_t memType,
                  const void* data, const std::vector<hsize_t>& dims, bool intermediateGroups);

Handle createFile(const std::string& path);   //!< truncates
//- A file held in memory (HDF5 core driver, nothing on disk): written out
//  whole by saveAtomically, so a failing disk meets our own write(2)
Handle createMemoryFile(const std::string& name);
//- Write the memory file f to PATH.tmp (write, fsync, close: every error
//  checked, errno named), then rename it over PATH; on a failure PATH.tmp is
//  removed, PATH is left as it was and IoError says why
void saveAtomically(hid_t f, const std::string& path);
Handle openFile(const std::string& path, bool write);
Handle createGroup(hid_t loc, const std::string& name);
Handle openGroup(hid_t loc, const std::string& name);
bool exists(hid_t loc, const std::string& name);
void remove(hid_t loc, const std::string& name);
std::vector<std::string> children(hid_t loc);

void write(hid_t loc, const std::string& name, const std::vector<double>& v);
void write(hid_t loc, const std::string& name, const std::vector<std::int64_t>& v);
void write(hid_t loc, const std::string& name, const std::vector<std::int32_t>& v);
void write(hid_t loc, const std::string& name, const std::vector<std::int8_t>& v);
void write(hid_t loc, const std::string& name, const std::vector<Vec3>& v); //!< [N,3]
void write(hid_t loc, const std::string& name, const std::vector<std::string>& v);

void read(hid_t loc, const std::string& name, std::vector<double>& v);
void read(hid_t loc, const std::string& name, std::vector<std::int64_t>& v);
void read(hid_t loc, const std::string& name, std::vector<std::int32_t>& v);
void read(hid_t loc, const std::string& name, std::vector<std::int8_t>& v);
void read(hid_t loc, const std::string& name, std::vector<Vec3>& v);

void attribute(hid_t loc, const std::string& name, double v);
void attribute(hid_t loc, const std::string& name, std::int64_t v);
void attribute(hid_t loc, const std::string& name, const std::string& v);
double readDouble(hid_t loc, const std::string& name);
std::int64_t readInt(hid_t loc, const std::string& name);
std::string readString(hid_t loc, const std::string& name);

} // namespace demcore::h5
