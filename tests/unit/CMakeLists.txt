set(TEST_LIBRARIES dilatant-core)
deal_ii_pickup_tests()
