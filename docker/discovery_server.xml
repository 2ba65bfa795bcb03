<?xml version="1.0" encoding="UTF-8" ?>
<!--
  A Fast DDS Discovery Server run by an Umbra process (docker/compose.yaml,
  profile "discovery"): `umbra status` with this file and the profile below.
  Clients find it with ROS_DISCOVERY_SERVER=<host>:11811, which makes every
  participant whose profile uses simple discovery (umbra_network does) a
  CLIENT of server 0, whose GUID prefix is the one below.

  Why not fast-discovery-server (fastdds-tools 2.9.1): it segfaults as soon as
  a client announces an Umbra endpoint, while turning the complete TypeObject
  of a type with a sequence of structs into a DynamicType it has not
  registered (Fast-DDS issue 3296). An Umbra process has the types registered.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>umbra_ds_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="umbra_discovery_server">
      <rtps>
        <name>umbra-discovery-server</name>
        <!-- Server 0 of ROS_DISCOVERY_SERVER: "DS" 00 "_EPROSIMA" -->
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>umbra_ds_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <leaseDuration>
              <sec>10</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>2</sec>
            </leaseAnnouncement>
          </discovery_config>
          <!-- Every interface of the container, port 11811. -->
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>0.0.0.0</address>
                <port>11811</port>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
