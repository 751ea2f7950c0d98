# placeholder until the DDS glue lands
