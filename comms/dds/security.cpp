#include "comms/dds/security.hpp"

#include <stdexcept>

namespace aw::comms::dds {
namespace {

std::string plugin(const char* name) {
  const std::string dir = AW_DDS_SECURITY_DIR;
  return dir.empty() ? std::string(name) : dir + "/lib" + name + ".so";
}

std::string file_uri(const std::filesystem::path& p, const char* what) {
  if (!std::filesystem::exists(p)) {
    throw std::runtime_error("DDS security: " + std::string(what) + " '" + p.string() +
                             "' does not exist (generate it with scripts/make-dds-security)");
  }
  return "file:" + std::filesystem::absolute(p).string();
}

}  // namespace

SecurityFiles security_files_in(const std::filesystem::path& dir, const std::string& name) {
  return {dir / "identity_ca.pem",    dir / (name + "_cert.pem"), dir / (name + "_key.pem"),
          dir / "permissions_ca.pem", dir / "governance.p7s",     dir / "permissions.p7s"};
}

void apply_security(dds_qos_t* qos, const SecurityFiles& f) {
  struct Plugin {
    const char* key;
    const char* library;
    const char* init;
    const char* finalize;
  };
  static constexpr Plugin plugins[] = {
      {"auth", "dds_security_auth", "init_authentication", "finalize_authentication"},
      {"crypto", "dds_security_crypto", "init_crypto", "finalize_crypto"},
      {"access", "dds_security_ac", "init_access_control", "finalize_access_control"}};
  for (const Plugin& p : plugins) {
    const std::string base = std::string("dds.sec.") + p.key + ".library.";
    dds_qset_prop(qos, (base + "path").c_str(), plugin(p.library).c_str());
    dds_qset_prop(qos, (base + "init").c_str(), p.init);
    dds_qset_prop(qos, (base + "finalize").c_str(), p.finalize);
  }
  dds_qset_prop(qos, "dds.sec.auth.identity_ca", file_uri(f.identity_ca, "identity CA").c_str());
  dds_qset_prop(qos, "dds.sec.auth.identity_certificate",
                file_uri(f.identity_certificate, "identity certificate").c_str());
  dds_qset_prop(qos, "dds.sec.auth.private_key", file_uri(f.private_key, "private key").c_str());
  dds_qset_prop(qos, "dds.sec.access.permissions_ca",
                file_uri(f.permissions_ca, "permissions CA").c_str());
  dds_qset_prop(qos, "dds.sec.access.governance", file_uri(f.governance, "governance").c_str());
  dds_qset_prop(qos, "dds.sec.access.permissions", file_uri(f.permissions, "permissions").c_str());
}

}  // namespace aw::comms::dds
