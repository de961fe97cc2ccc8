int ff_placeholder_ref = 0;
