// Owning handles for Cyclone DDS entities, and a participant on a domain
// with an optional configuration. Start-up and shut-down only (not RT).
//
// DdsParticipant::open(domain_id, config_xml): with a non-empty config the
// domain is created from it (dds_create_domain) unless this process already
// created that domain, in which case the existing one is shared; with an
// empty config Cyclone reads CYCLONEDDS_URI (or its defaults).
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <string>

#include "hal/interfaces/status.hpp"
#include "messages/link_qos.hpp"

namespace navbox::link {

/// dds_delete on destruction (0 = none).
class DdsEntity {
 public:
  DdsEntity() = default;
  explicit DdsEntity(dds_entity_t e) : e_(e) {}
  DdsEntity(const DdsEntity&) = delete;
  DdsEntity& operator=(const DdsEntity&) = delete;
  DdsEntity(DdsEntity&& o) noexcept : e_(o.release()) {}
  DdsEntity& operator=(DdsEntity&& o) noexcept {
    if (this != &o) reset(o.release());
    return *this;
  }
  ~DdsEntity() { reset(); }

  [[nodiscard]] dds_entity_t get() const { return e_; }
  [[nodiscard]] bool valid() const { return e_ > 0; }
  dds_entity_t release() {
    const dds_entity_t e = e_;
    e_ = 0;
    return e;
  }
  void reset(dds_entity_t e = 0) {
    if (e_ > 0) dds_delete(e_);
    e_ = e;
  }

 private:
  dds_entity_t e_ = 0;
};

class DdsParticipant {
 public:
  DdsParticipant() = default;
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;
  ~DdsParticipant() { close(); }

  hal::Status open(std::uint32_t domain_id, const std::string& config_xml);
  void close();

  [[nodiscard]] dds_entity_t get() const { return participant_.get(); }
  /// Cyclone's text for the last failure (dds_strretcode), "" if none.
  [[nodiscard]] const char* error_detail() const { return error_detail_; }

  /// Topic of type `descriptor` named `name` (owned by the participant).
  hal::Status create_topic(const dds_topic_descriptor_t* descriptor, const char* name,
                           dds_entity_t& topic);
  hal::Status create_writer(dds_entity_t topic, LinkTopic t, const LinkQosOptions& o,
                            DdsEntity& writer);
  hal::Status create_reader(dds_entity_t topic, LinkTopic t, const LinkQosOptions& o,
                            DdsEntity& reader);

 private:
  hal::Status fail(const char* what, dds_return_t rc);

  DdsEntity participant_;
  DdsEntity domain_;  // only when this participant created the domain
  const char* error_detail_ = "";
};

}  // namespace navbox::link
