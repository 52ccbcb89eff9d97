<?xml version="1.0" encoding="UTF-8"?>
<!-- Containers do not share IPC: keep Fast DDS off shared memory (which would discover
     peers but carry no data) and on UDP with buffers sized for the weights. The config's
     transport.kind UDP_ONLY does the same from code; this profile is for peers that are
     not lsnav. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>udp</transport_id>
      <type>UDPv4</type>
      <sendBufferSize>4194304</sendBufferSize>
      <receiveBufferSize>4194304</receiveBufferSize>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="lsnav_udp" is_default_profile="true">
    <rtps>
      <userTransports><transport_id>udp</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
