dmsnav_layer(NAME bt DEPS dmsnav::core PRIVATE_DEPS tinyxml2::tinyxml2)
