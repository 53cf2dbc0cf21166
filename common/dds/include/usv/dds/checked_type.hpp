#pragma once
// fastddsgen's PubSubTypes catch only fastcdr's NotEnoughMemoryException while decoding, so a
// sample with a bad encapsulation header (BadParamException from read_encapsulation), or any
// other decoding failure, escapes DataReader::take() as an exception: one malformed sample
// from any participant on the domain would end the node that reads it (found while writing
// fuzz/inputs/fuzz_cdr.cpp; tests/dds/checked_type_test.cpp shows the generated type throw).
// CheckedType<T> is T whose deserialize() reports every decoding failure as `false`, as Fast
// DDS expects: the sample is dropped and the reader goes on.
// Node::make_reader/make_writer register every type through it.
#include <fastcdr/exceptions/Exception.h>

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <new>

namespace usv::dds {

template <class PubSubType>
class CheckedType : public PubSubType {
 public:
  using type = typename PubSubType::type;

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    } catch (const std::bad_alloc&) {
      return false;
    }
  }
};

}  // namespace usv::dds
