dmsnav_layer(NAME nav DEPS dmsnav::core dmsnav::bt)
