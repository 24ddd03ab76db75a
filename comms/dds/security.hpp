// DDS Security (OMG DDS-Security 1.1, the builtin plugins shipped with Cyclone DDS):
// authentication by X.509 certificates under an identity CA, access control by a signed
// governance document (which topics are protected) and a signed permissions document
// (which subject may publish or subscribe to which topic), and AES-GCM encryption.
// scripts/make-dds-security generates a test CA, the identities and the signed documents
// from data/dds/security/*.xml.
#pragma once

#include <dds/dds.h>

#include <filesystem>
#include <string>

namespace aw::comms::dds {

struct SecurityFiles {
  std::filesystem::path identity_ca;           // PEM, the CA that signs identities
  std::filesystem::path identity_certificate;  // PEM, this participant's certificate
  std::filesystem::path private_key;           // PEM, this participant's key
  std::filesystem::path permissions_ca;        // PEM, the CA that signs the documents
  std::filesystem::path governance;            // S/MIME signed governance XML
  std::filesystem::path permissions;           // S/MIME signed permissions XML
};

// The files scripts/make-dds-security writes in `dir` for the identity `name`
// (name_cert.pem, name_key.pem, shared CA certificates and signed documents).
SecurityFiles security_files_in(const std::filesystem::path& dir, const std::string& name);

// Sets the dds.sec.* properties that load the builtin plugins with these files; throws
// std::runtime_error naming the first file that does not exist.
void apply_security(dds_qos_t* participant_qos, const SecurityFiles& files);

}  // namespace aw::comms::dds
