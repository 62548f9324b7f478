# An example configuration of radbias-gateway (tools/gateway/README.md): the
# same settings as its options, which win over these on the command line.
# Relative paths are relative to this file's directory.
udp:                           # live ASTERIX CAT048/CAT034/CAT021, GROUP:PORT[@IFACE][/from=SOURCE]
  - 232.1.1.11:21111@eth0      # e.g. the radar LAN ...
  - 232.2.1.11:21111@eth1      # ... and its redundant twin: second copies dropped
  # - 232.1.1.12:21112@eth0/from=10.1.12.5   # a radar on its own group, from its own address only
# copy_window_s: 2             # a datagram equal to one of the last 2 s (any group) is a copy
# cat021_edition: "0.23"       # CAT021 of old ADS-B ground stations (default 2.6: 2.1 ... 2.6)
# pcap: /var/lib/radbias/recording.pcap   # instead of udp: replay a capture
# rate: 1                                  # with pcap: 1, N times faster, or max
sites: /etc/radbias/sites.yaml # the radars (interfaces.md section 2); plots of others are skipped
domain_id: 0
qos_file: radbias-qos.xml
participant_profile: radbias_participant
# Discovery through Fast DDS discovery servers instead of multicast
# (deploy/discovery/README.md): ADDRESS:PORT, the Nth the server of id N.
# discovery_servers: [10.0.0.1:11811]
# batch: 64                    # up to 64 plots of a radar per radbias/plot_batches sample
# batch_span_s: 0.5
# wait_readers: 0              # live: publish whether or not a service listens
stats_interval_s: 10           # log the counters this often
# CAT063 out (tools/gateway/README.md, "CAT063 out"): the corrections of
# radbias/biases as sensor status messages to the trackers, ADDRESS:PORT[@IFACE]
# (multicast or unicast), from radbias's own SAC/SIC.
# cat063_out: [232.1.63.1:8600@eth0]
# cat063_sac: 25
# cat063_sic: 200
# cat063_service_id: 1
# cat063_exclusive: true       # with a hot-standby pair of services (ownership_strength)
# cat063_refresh_s: 10         # a radar's last record again after this long without one (0: never)
# DDS Security (deploy/security/README.md): the gateway's identity.
# security:
#   dir: /etc/radbias/security
#   identity: gateway-1
