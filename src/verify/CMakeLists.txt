# quatview_verify: reading an orientation back from pixels (Horn's closed-form absolute orientation).
quatview_layer(verify SOURCES horn.cpp pixel_orientation.cpp DEPENDS core image PRIVATE Eigen3::Eigen)
