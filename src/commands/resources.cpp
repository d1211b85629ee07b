#include "commands/resources.h"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>

namespace quatview {

std::string executableDirectory() {
  char path[PATH_MAX];
  const ssize_t length = readlink("/proc/self/exe", path, sizeof(path) - 1);
  if (length <= 0) return "";
  const std::string exe(path, static_cast<std::size_t>(length));
  const std::size_t slash = exe.rfind('/');
  return slash == std::string::npos ? "" : exe.substr(0, slash);
}

std::string resourcePath(const std::string& name) {
  const std::string directory = executableDirectory();
  if (!directory.empty()) {
    std::string installed = directory + "/../share/quatview/" + name;
    struct stat status {};
    if (stat(installed.c_str(), &status) == 0 && S_ISREG(status.st_mode)) return installed;
  }
  return std::string(QUATVIEW_SOURCE_ASSETS) + "/" + name;
}

std::string defaultModelPath() { return resourcePath("quatview_axes.gltf"); }

}  // namespace quatview
