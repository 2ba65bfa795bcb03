<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Umbra's Fast DDS participant profiles (transport/README.md).

  umbra_local   (default) Every process on this host, and nothing else:
                UDPv4 restricted to 127.0.0.1. Discovery is unicast to
                127.0.0.1 only - no multicast, no other interface. Peers are
                found through the initial peers list, which probes the first
                maxInitialPeersRange participant ports of the domain; 100
                covers the ~100 participants the RTPS port formula allows on a
                host.
                No shared memory: a SIGKILLed process leaves its SHM port
                behind, and a restarted process that reuses the port number
                never received reliable data again (seen with a killed and
                restarted agent); SHM segments also piled up in /dev/shm.
                The umbra_shm descriptor stays defined for profiles that want
                it on hosts without crash-restart.
  umbra_network UDPv4 on every interface with the standard multicast
                discovery, for several hosts or containers.
                Selected by UMBRA_TRANSPORT=network or a profile flag.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>umbra_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>umbra_udp_loopback</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>100</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>umbra_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="umbra_local">
      <rtps>
        <name>umbra</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>umbra_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>10</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>2</sec>
            </leaseAnnouncement>
          </discovery_config>
          <!-- A unicast list without a multicast list: no multicast discovery. -->
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="umbra_network">
      <rtps>
        <name>umbra</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>umbra_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>10</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>2</sec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
