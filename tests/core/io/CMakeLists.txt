# The one CSV writer: RFC 4180 quoting, shortest round-trip numbers, NaN and infinities.
ardrone_add_qtest(test_csv_writer SOURCES test_csv_writer.cpp)
