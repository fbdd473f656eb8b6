#pragma once
// Typed errors of demCore. A ConfigError names the file, the key, the value
// and the allowed range, so a bad input is fixed without reading the code.
#include <stdexcept>
#include <string>

namespace demcore
{

class ConfigError : public std::runtime_error
{
public:
    ConfigError(const std::string& file, const std::string& key,
                const std::string& value, const std::string& allowed)
        : std::runtime_error(file + ": key '" + key + "' = " + value
                             + " is not allowed: " + allowed),
          file_(file), key_(key)
    {}
    const std::string& file() const { return file_; }
    const std::string& key() const { return key_; }
private:
    std::string file_, key_;
};

//- An inconsistent set-up found by a component (e.g. the contact composer)
class SetupError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

//- An I/O failure (HDF5 file missing, wrong layout, ...)
class IoError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

} // namespace demcore
