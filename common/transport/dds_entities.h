#pragma once

// Internal to common/transport: the Fast DDS objects a DdsParticipant owns.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "common/transport/dds_participant.h"

namespace lsnav::common {

struct DdsParticipant::Entities {
  eprosima::fastdds::dds::DomainParticipant* participant = nullptr;
  eprosima::fastdds::dds::Publisher* publisher = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber = nullptr;
};

}  // namespace lsnav::common
