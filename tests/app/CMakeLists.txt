set(TEST_TARGET dilatant)
deal_ii_pickup_tests()
