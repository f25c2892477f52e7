set(the_description "Sub-pixel chessboard corner localization by blurred-corner model fitting")
ocv_define_module(subpix opencv_core opencv_imgproc OPTIONAL opencv_calib3d opencv_3d opencv_geometry opencv_calib opencv_objdetect WRAP python)
