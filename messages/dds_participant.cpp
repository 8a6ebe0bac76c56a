#include "messages/dds_participant.hpp"

namespace navbox::link {

hal::Status DdsParticipant::fail(const char* what, dds_return_t rc) {
  error_detail_ = dds_strretcode(rc);
  return hal::Status::failure(hal::Errc::kIo, what, 0);
}

hal::Status DdsParticipant::open(std::uint32_t domain_id, const std::string& config_xml) {
  close();
  if (domain_id >= 230) {
    error_detail_ = "domain id must be 0..229";
    return hal::Status::failure(hal::Errc::kInvalidArgument, "dds domain id", 0);
  }
  if (!config_xml.empty()) {
    const dds_entity_t d = dds_create_domain(domain_id, config_xml.c_str());
    if (d > 0) {
      domain_.reset(d);
    } else if (d != DDS_RETCODE_PRECONDITION_NOT_MET) {  // not-met: domain exists in this process
      return fail("dds_create_domain", d);
    }
  }
  const dds_entity_t p = dds_create_participant(domain_id, nullptr, nullptr);
  if (p < 0) {
    domain_.reset();
    return fail("dds_create_participant", p);
  }
  participant_.reset(p);
  return hal::Status::success();
}

void DdsParticipant::close() {
  participant_.reset();
  domain_.reset();
}

hal::Status DdsParticipant::create_topic(const dds_topic_descriptor_t* descriptor, const char* name,
                                         dds_entity_t& topic) {
  topic = dds_create_topic(participant_.get(), descriptor, name, nullptr, nullptr);
  return topic < 0 ? fail("dds_create_topic", topic) : hal::Status::success();
}

hal::Status DdsParticipant::create_writer(dds_entity_t topic, LinkTopic t, const LinkQosOptions& o,
                                          DdsEntity& writer) {
  const QosPtr q = writer_qos(t, o);
  const dds_entity_t w = dds_create_writer(participant_.get(), topic, q.get(), nullptr);
  if (w < 0) return fail("dds_create_writer", w);
  writer.reset(w);
  return hal::Status::success();
}

hal::Status DdsParticipant::create_reader(dds_entity_t topic, LinkTopic t, const LinkQosOptions& o,
                                          DdsEntity& reader) {
  const QosPtr q = reader_qos(t, o);
  const dds_entity_t r = dds_create_reader(participant_.get(), topic, q.get(), nullptr);
  if (r < 0) return fail("dds_create_reader", r);
  reader.reset(r);
  return hal::Status::success();
}

}  // namespace navbox::link
