dmsnav_layer(NAME sim DEPS dmsnav::core)
