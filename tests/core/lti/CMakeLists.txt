# LTI toolkit: polynomials, transfer functions, state space, Pade, discretisation, responses.
ardrone_add_qtest(test_lti SOURCES test_lti.cpp)
ardrone_add_qtest(test_delayed_feedback SOURCES test_delayed_feedback.cpp)
