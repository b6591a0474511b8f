#include "inkshape/host/pen/device_access.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <grp.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

namespace inkshape::host {

namespace {

std::string user_name(uid_t uid) {
  if (const passwd* p = ::getpwuid(uid)) return p->pw_name;
  return "uid " + std::to_string(uid);
}

std::string group_name(gid_t gid) {
  if (const group* g = ::getgrgid(gid)) return g->gr_name;
  return "gid " + std::to_string(gid);
}

/// "owner root, group input, mode 0660".
std::string ownership(const struct stat& st) {
  char mode[8];
  std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
  return "owner " + user_name(st.st_uid) + ", group " + group_name(st.st_gid) + ", mode " + mode;
}

}  // namespace

std::string udev_rules_path() {
  std::error_code ec;
  if (std::filesystem::exists(INKSHAPE_UDEV_RULES_INSTALLED, ec)) return INKSHAPE_UDEV_RULES_INSTALLED;
  return INKSHAPE_UDEV_RULES_SOURCE;
}

DeviceAccess device_access(const std::string& node) {
  DeviceAccess a;
  struct stat st {};
  if (::stat(node.c_str(), &st) != 0) {
    a.problem = "cannot open " + node + ": it does not exist (" + std::string(std::strerror(errno)) +
                "): the tablet is unplugged or the path is wrong";
    a.fix = "plug the tablet in, or list the tablets with `inkshape-replay devices`";
    return a;
  }
  const bool can_read = ::access(node.c_str(), R_OK) == 0, can_write = ::access(node.c_str(), W_OK) == 0;
  if (can_read && can_write) {
    a.ok = true;
    return a;
  }
  const std::string missing = !can_read && !can_write ? "read and write" : !can_read ? "read" : "write";
  const std::string me = user_name(::getuid());
  a.problem = "cannot open " + node + ": user " + me + " lacks " + missing + " permission (" + ownership(st) + ")";
  a.fix = "install inkshape's udev rule, which opens pen tablets to the logged-in user: sudo install -m 644 " +
          udev_rules_path() + " /etc/udev/rules.d/ && sudo udevadm control --reload && sudo udevadm trigger" +
          " (then unplug and replug the tablet); or, until the next replug: sudo setfacl -m u:" + me + ":rw " + node;
  return a;
}

}  // namespace inkshape::host
