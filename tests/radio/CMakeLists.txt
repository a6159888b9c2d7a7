# Unit tests of core/radio: CRTP packets and codec, the Crazyradio USB protocol, radio URIs, link statistics.
swarm_add_test(NAME tst_crtppacket SOURCES tst_crtppacket.cpp LIBRARIES swarm::radio LABELS unit)
swarm_add_test(NAME tst_crtpcodec SOURCES tst_crtpcodec.cpp LIBRARIES swarm::radio LABELS unit)
swarm_add_test(NAME tst_crazyradioprotocol SOURCES tst_crazyradioprotocol.cpp LIBRARIES swarm::radio LABELS unit)
swarm_add_test(NAME tst_radiouri SOURCES tst_radiouri.cpp LIBRARIES swarm::radio LABELS unit)
swarm_add_test(NAME tst_linkstatistics SOURCES tst_linkstatistics.cpp LIBRARIES swarm::radio LABELS unit)
