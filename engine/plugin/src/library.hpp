#pragma once
// A loaded plug-in library (private to the host).
#include <filesystem>

#include <boost/dll/shared_library.hpp>

namespace scn::plugin {

class Library {
 public:
  boost::dll::shared_library lib;
  std::filesystem::path path;
};

}  // namespace scn::plugin
