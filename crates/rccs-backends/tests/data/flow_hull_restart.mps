NAME          gen-r0-t3-o0-4x3-n12-s1
ROWS
 N  obj
 E  ori_onehot_0_0
 E  ori_onehot_0_1
 E  ori_onehot_0_2
 E  ori_onehot_0_3
 E  ori_onehot_0_4
 E  ori_onehot_0_5
 E  ori_onehot_0_6
 E  ori_onehot_0_7
 E  ori_onehot_0_8
 E  ori_onehot_0_9
 E  ori_onehot_0_10
 E  ori_onehot_0_11
 E  ori_onehot_0_12
 E  sigma_def_0_0
 E  speed_update_0_0
 E  dx_def_0_0
 E  dy_def_0_0
 E  sigma_def_0_1
 E  speed_update_0_1
 E  dx_def_0_1
 E  dy_def_0_1
 E  sigma_def_0_2
 E  speed_update_0_2
 E  dx_def_0_2
 E  dy_def_0_2
 E  sigma_def_0_3
 E  speed_update_0_3
 E  dx_def_0_3
 E  dy_def_0_3
 E  sigma_def_0_4
 E  speed_update_0_4
 E  dx_def_0_4
 E  dy_def_0_4
 E  sigma_def_0_5
 E  speed_update_0_5
 E  dx_def_0_5
 E  dy_def_0_5
 E  sigma_def_0_6
 E  speed_update_0_6
 E  dx_def_0_6
 E  dy_def_0_6
 E  sigma_def_0_7
 E  speed_update_0_7
 E  dx_def_0_7
 E  dy_def_0_7
 E  sigma_def_0_8
 E  speed_update_0_8
 E  dx_def_0_8
 E  dy_def_0_8
 E  sigma_def_0_9
 E  speed_update_0_9
 E  dx_def_0_9
 E  dy_def_0_9
 E  sigma_def_0_10
 E  speed_update_0_10
 E  dx_def_0_10
 E  dy_def_0_10
 E  sigma_def_0_11
 E  speed_update_0_11
 E  dx_def_0_11
 E  dy_def_0_11
 E  ori_onehot_1_0
 E  ori_onehot_1_1
 E  ori_onehot_1_2
 E  ori_onehot_1_3
 E  ori_onehot_1_4
 E  ori_onehot_1_5
 E  ori_onehot_1_6
 E  ori_onehot_1_7
 E  ori_onehot_1_8
 E  ori_onehot_1_9
 E  ori_onehot_1_10
 E  ori_onehot_1_11
 E  ori_onehot_1_12
 E  sigma_def_1_0
 E  speed_update_1_0
 E  dx_def_1_0
 E  dy_def_1_0
 L  dyn_hull_up_1_0_7
 E  dyn_hull_sigma_1_0
 E  dyn_hull_x_1_0
 E  dyn_hull_y_1_0
 E  sigma_def_1_1
 E  speed_update_1_1
 E  dx_def_1_1
 E  dy_def_1_1
 L  dyn_hull_up_1_1_0
 L  dyn_hull_up_1_1_1
 L  dyn_hull_up_1_1_2
 L  dyn_hull_up_1_1_3
 L  dyn_hull_up_1_1_4
 L  dyn_hull_up_1_1_5
 L  dyn_hull_up_1_1_6
 L  dyn_hull_up_1_1_7
 L  dyn_hull_up_1_1_8
 L  dyn_hull_up_1_1_9
 L  dyn_hull_up_1_1_10
 L  dyn_hull_up_1_1_11
 E  dyn_hull_sigma_1_1
 E  dyn_hull_x_1_1
 E  dyn_hull_y_1_1
 E  sigma_def_1_2
 E  speed_update_1_2
 E  dx_def_1_2
 E  dy_def_1_2
 L  dyn_hull_up_1_2_0
 L  dyn_hull_up_1_2_1
 L  dyn_hull_up_1_2_2
 L  dyn_hull_up_1_2_3
 L  dyn_hull_up_1_2_4
 L  dyn_hull_up_1_2_5
 L  dyn_hull_up_1_2_6
 L  dyn_hull_up_1_2_7
 L  dyn_hull_up_1_2_8
 L  dyn_hull_up_1_2_9
 L  dyn_hull_up_1_2_10
 L  dyn_hull_up_1_2_11
 E  dyn_hull_sigma_1_2
 E  dyn_hull_x_1_2
 E  dyn_hull_y_1_2
 E  sigma_def_1_3
 E  speed_update_1_3
 E  dx_def_1_3
 E  dy_def_1_3
 L  dyn_hull_up_1_3_0
 L  dyn_hull_up_1_3_1
 L  dyn_hull_up_1_3_2
 L  dyn_hull_up_1_3_3
 L  dyn_hull_up_1_3_4
 L  dyn_hull_up_1_3_5
 L  dyn_hull_up_1_3_6
 L  dyn_hull_up_1_3_7
 L  dyn_hull_up_1_3_8
 L  dyn_hull_up_1_3_9
 L  dyn_hull_up_1_3_10
 L  dyn_hull_up_1_3_11
 E  dyn_hull_sigma_1_3
 E  dyn_hull_x_1_3
 E  dyn_hull_y_1_3
 E  sigma_def_1_4
 E  speed_update_1_4
 E  dx_def_1_4
 E  dy_def_1_4
 L  dyn_hull_up_1_4_0
 L  dyn_hull_up_1_4_1
 L  dyn_hull_up_1_4_2
 L  dyn_hull_up_1_4_3
 L  dyn_hull_up_1_4_4
 L  dyn_hull_up_1_4_5
 L  dyn_hull_up_1_4_6
 L  dyn_hull_up_1_4_7
 L  dyn_hull_up_1_4_8
 L  dyn_hull_up_1_4_9
 L  dyn_hull_up_1_4_10
 L  dyn_hull_up_1_4_11
 E  dyn_hull_sigma_1_4
 E  dyn_hull_x_1_4
 E  dyn_hull_y_1_4
 E  sigma_def_1_5
 E  speed_update_1_5
 E  dx_def_1_5
 E  dy_def_1_5
 L  dyn_hull_up_1_5_0
 L  dyn_hull_up_1_5_1
 L  dyn_hull_up_1_5_2
 L  dyn_hull_up_1_5_3
 L  dyn_hull_up_1_5_4
 L  dyn_hull_up_1_5_5
 L  dyn_hull_up_1_5_6
 L  dyn_hull_up_1_5_7
 L  dyn_hull_up_1_5_8
 L  dyn_hull_up_1_5_9
 L  dyn_hull_up_1_5_10
 L  dyn_hull_up_1_5_11
 E  dyn_hull_sigma_1_5
 E  dyn_hull_x_1_5
 E  dyn_hull_y_1_5
 E  sigma_def_1_6
 E  speed_update_1_6
 E  dx_def_1_6
 E  dy_def_1_6
 L  dyn_hull_up_1_6_0
 L  dyn_hull_up_1_6_1
 L  dyn_hull_up_1_6_2
 L  dyn_hull_up_1_6_3
 L  dyn_hull_up_1_6_4
 L  dyn_hull_up_1_6_5
 L  dyn_hull_up_1_6_6
 L  dyn_hull_up_1_6_7
 L  dyn_hull_up_1_6_8
 L  dyn_hull_up_1_6_9
 L  dyn_hull_up_1_6_10
 L  dyn_hull_up_1_6_11
 E  dyn_hull_sigma_1_6
 E  dyn_hull_x_1_6
 E  dyn_hull_y_1_6
 E  sigma_def_1_7
 E  speed_update_1_7
 E  dx_def_1_7
 E  dy_def_1_7
 L  dyn_hull_up_1_7_0
 L  dyn_hull_up_1_7_1
 L  dyn_hull_up_1_7_2
 L  dyn_hull_up_1_7_3
 L  dyn_hull_up_1_7_4
 L  dyn_hull_up_1_7_5
 L  dyn_hull_up_1_7_6
 L  dyn_hull_up_1_7_7
 L  dyn_hull_up_1_7_8
 L  dyn_hull_up_1_7_9
 L  dyn_hull_up_1_7_10
 L  dyn_hull_up_1_7_11
 E  dyn_hull_sigma_1_7
 E  dyn_hull_x_1_7
 E  dyn_hull_y_1_7
 E  sigma_def_1_8
 E  speed_update_1_8
 E  dx_def_1_8
 E  dy_def_1_8
 L  dyn_hull_up_1_8_0
 L  dyn_hull_up_1_8_1
 L  dyn_hull_up_1_8_2
 L  dyn_hull_up_1_8_3
 L  dyn_hull_up_1_8_4
 L  dyn_hull_up_1_8_5
 L  dyn_hull_up_1_8_6
 L  dyn_hull_up_1_8_7
 L  dyn_hull_up_1_8_8
 L  dyn_hull_up_1_8_9
 L  dyn_hull_up_1_8_10
 L  dyn_hull_up_1_8_11
 E  dyn_hull_sigma_1_8
 E  dyn_hull_x_1_8
 E  dyn_hull_y_1_8
 E  sigma_def_1_9
 E  speed_update_1_9
 E  dx_def_1_9
 E  dy_def_1_9
 L  dyn_hull_up_1_9_0
 L  dyn_hull_up_1_9_1
 L  dyn_hull_up_1_9_2
 L  dyn_hull_up_1_9_3
 L  dyn_hull_up_1_9_4
 L  dyn_hull_up_1_9_5
 L  dyn_hull_up_1_9_6
 L  dyn_hull_up_1_9_7
 L  dyn_hull_up_1_9_8
 L  dyn_hull_up_1_9_9
 L  dyn_hull_up_1_9_10
 L  dyn_hull_up_1_9_11
 E  dyn_hull_sigma_1_9
 E  dyn_hull_x_1_9
 E  dyn_hull_y_1_9
 E  sigma_def_1_10
 E  speed_update_1_10
 E  dx_def_1_10
 E  dy_def_1_10
 L  dyn_hull_up_1_10_0
 L  dyn_hull_up_1_10_1
 L  dyn_hull_up_1_10_2
 L  dyn_hull_up_1_10_3
 L  dyn_hull_up_1_10_4
 L  dyn_hull_up_1_10_5
 L  dyn_hull_up_1_10_6
 L  dyn_hull_up_1_10_7
 L  dyn_hull_up_1_10_8
 L  dyn_hull_up_1_10_9
 L  dyn_hull_up_1_10_10
 L  dyn_hull_up_1_10_11
 E  dyn_hull_sigma_1_10
 E  dyn_hull_x_1_10
 E  dyn_hull_y_1_10
 E  sigma_def_1_11
 E  speed_update_1_11
 E  dx_def_1_11
 E  dy_def_1_11
 L  dyn_hull_up_1_11_0
 L  dyn_hull_up_1_11_1
 L  dyn_hull_up_1_11_2
 L  dyn_hull_up_1_11_3
 L  dyn_hull_up_1_11_4
 L  dyn_hull_up_1_11_5
 L  dyn_hull_up_1_11_6
 L  dyn_hull_up_1_11_7
 L  dyn_hull_up_1_11_8
 L  dyn_hull_up_1_11_9
 L  dyn_hull_up_1_11_10
 L  dyn_hull_up_1_11_11
 E  dyn_hull_sigma_1_11
 E  dyn_hull_x_1_11
 E  dyn_hull_y_1_11
 L  lead_x_up_1_1_0
 L  lead_x_lo_1_1_0
 L  lead_y_up_1_1_0
 L  lead_y_lo_1_1_0
 L  lead_x_up_1_1_1
 L  lead_x_lo_1_1_1
 L  lead_y_up_1_1_1
 L  lead_y_lo_1_1_1
 L  lead_x_up_1_1_2
 L  lead_x_lo_1_1_2
 L  lead_y_up_1_1_2
 L  lead_y_lo_1_1_2
 L  lead_x_up_1_1_3
 L  lead_x_lo_1_1_3
 L  lead_y_up_1_1_3
 L  lead_y_lo_1_1_3
 L  lead_x_up_1_1_4
 L  lead_x_lo_1_1_4
 L  lead_y_up_1_1_4
 L  lead_y_lo_1_1_4
 L  lead_x_up_1_1_5
 L  lead_x_lo_1_1_5
 L  lead_y_up_1_1_5
 L  lead_y_lo_1_1_5
 L  lead_x_up_1_1_6
 L  lead_x_lo_1_1_6
 L  lead_y_up_1_1_6
 L  lead_y_lo_1_1_6
 L  lead_x_up_1_1_7
 L  lead_x_lo_1_1_7
 L  lead_y_up_1_1_7
 L  lead_y_lo_1_1_7
 L  lead_x_up_1_1_8
 L  lead_x_lo_1_1_8
 L  lead_y_up_1_1_8
 L  lead_y_lo_1_1_8
 L  lead_x_up_1_1_9
 L  lead_x_lo_1_1_9
 L  lead_y_up_1_1_9
 L  lead_y_lo_1_1_9
 L  lead_x_up_1_1_10
 L  lead_x_lo_1_1_10
 L  lead_y_up_1_1_10
 L  lead_y_lo_1_1_10
 L  lead_x_up_1_1_11
 L  lead_x_lo_1_1_11
 L  lead_y_up_1_1_11
 L  lead_y_lo_1_1_11
 L  lead_x_up_1_2_0
 L  lead_x_lo_1_2_0
 L  lead_y_up_1_2_0
 L  lead_y_lo_1_2_0
 L  lead_x_up_1_2_1
 L  lead_x_lo_1_2_1
 L  lead_y_up_1_2_1
 L  lead_y_lo_1_2_1
 L  lead_x_up_1_2_2
 L  lead_x_lo_1_2_2
 L  lead_y_up_1_2_2
 L  lead_y_lo_1_2_2
 L  lead_x_up_1_2_3
 L  lead_x_lo_1_2_3
 L  lead_y_up_1_2_3
 L  lead_y_lo_1_2_3
 L  lead_x_up_1_2_4
 L  lead_x_lo_1_2_4
 L  lead_y_up_1_2_4
 L  lead_y_lo_1_2_4
 L  lead_x_up_1_2_5
 L  lead_x_lo_1_2_5
 L  lead_y_up_1_2_5
 L  lead_y_lo_1_2_5
 L  lead_x_up_1_2_6
 L  lead_x_lo_1_2_6
 L  lead_y_up_1_2_6
 L  lead_y_lo_1_2_6
 L  lead_x_up_1_2_7
 L  lead_x_lo_1_2_7
 L  lead_y_up_1_2_7
 L  lead_y_lo_1_2_7
 L  lead_x_up_1_2_8
 L  lead_x_lo_1_2_8
 L  lead_y_up_1_2_8
 L  lead_y_lo_1_2_8
 L  lead_x_up_1_2_9
 L  lead_x_lo_1_2_9
 L  lead_y_up_1_2_9
 L  lead_y_lo_1_2_9
 L  lead_x_up_1_2_10
 L  lead_x_lo_1_2_10
 L  lead_y_up_1_2_10
 L  lead_y_lo_1_2_10
 L  lead_x_up_1_2_11
 L  lead_x_lo_1_2_11
 L  lead_y_up_1_2_11
 L  lead_y_lo_1_2_11
 L  lead_x_up_1_3_0
 L  lead_x_lo_1_3_0
 L  lead_y_up_1_3_0
 L  lead_y_lo_1_3_0
 L  lead_x_up_1_3_1
 L  lead_x_lo_1_3_1
 L  lead_y_up_1_3_1
 L  lead_y_lo_1_3_1
 L  lead_x_up_1_3_2
 L  lead_x_lo_1_3_2
 L  lead_y_up_1_3_2
 L  lead_y_lo_1_3_2
 L  lead_x_up_1_3_3
 L  lead_x_lo_1_3_3
 L  lead_y_up_1_3_3
 L  lead_y_lo_1_3_3
 L  lead_x_up_1_3_4
 L  lead_x_lo_1_3_4
 L  lead_y_up_1_3_4
 L  lead_y_lo_1_3_4
 L  lead_x_up_1_3_5
 L  lead_x_lo_1_3_5
 L  lead_y_up_1_3_5
 L  lead_y_lo_1_3_5
 L  lead_x_up_1_3_6
 L  lead_x_lo_1_3_6
 L  lead_y_up_1_3_6
 L  lead_y_lo_1_3_6
 L  lead_x_up_1_3_7
 L  lead_x_lo_1_3_7
 L  lead_y_up_1_3_7
 L  lead_y_lo_1_3_7
 L  lead_x_up_1_3_8
 L  lead_x_lo_1_3_8
 L  lead_y_up_1_3_8
 L  lead_y_lo_1_3_8
 L  lead_x_up_1_3_9
 L  lead_x_lo_1_3_9
 L  lead_y_up_1_3_9
 L  lead_y_lo_1_3_9
 L  lead_x_up_1_3_10
 L  lead_x_lo_1_3_10
 L  lead_y_up_1_3_10
 L  lead_y_lo_1_3_10
 L  lead_x_up_1_3_11
 L  lead_x_lo_1_3_11
 L  lead_y_up_1_3_11
 L  lead_y_lo_1_3_11
 L  lead_x_up_1_4_0
 L  lead_x_lo_1_4_0
 L  lead_y_up_1_4_0
 L  lead_y_lo_1_4_0
 L  lead_x_up_1_4_1
 L  lead_x_lo_1_4_1
 L  lead_y_up_1_4_1
 L  lead_y_lo_1_4_1
 L  lead_x_up_1_4_2
 L  lead_x_lo_1_4_2
 L  lead_y_up_1_4_2
 L  lead_y_lo_1_4_2
 L  lead_x_up_1_4_3
 L  lead_x_lo_1_4_3
 L  lead_y_up_1_4_3
 L  lead_y_lo_1_4_3
 L  lead_x_up_1_4_4
 L  lead_x_lo_1_4_4
 L  lead_y_up_1_4_4
 L  lead_y_lo_1_4_4
 L  lead_x_up_1_4_5
 L  lead_x_lo_1_4_5
 L  lead_y_up_1_4_5
 L  lead_y_lo_1_4_5
 L  lead_x_up_1_4_6
 L  lead_x_lo_1_4_6
 L  lead_y_up_1_4_6
 L  lead_y_lo_1_4_6
 L  lead_x_up_1_4_7
 L  lead_x_lo_1_4_7
 L  lead_y_up_1_4_7
 L  lead_y_lo_1_4_7
 L  lead_x_up_1_4_8
 L  lead_x_lo_1_4_8
 L  lead_y_up_1_4_8
 L  lead_y_lo_1_4_8
 L  lead_x_up_1_4_9
 L  lead_x_lo_1_4_9
 L  lead_y_up_1_4_9
 L  lead_y_lo_1_4_9
 L  lead_x_up_1_4_10
 L  lead_x_lo_1_4_10
 L  lead_y_up_1_4_10
 L  lead_y_lo_1_4_10
 L  lead_x_up_1_4_11
 L  lead_x_lo_1_4_11
 L  lead_y_up_1_4_11
 L  lead_y_lo_1_4_11
 L  lead_x_up_1_5_0
 L  lead_x_lo_1_5_0
 L  lead_y_up_1_5_0
 L  lead_y_lo_1_5_0
 L  lead_x_up_1_5_1
 L  lead_x_lo_1_5_1
 L  lead_y_up_1_5_1
 L  lead_y_lo_1_5_1
 L  lead_x_up_1_5_2
 L  lead_x_lo_1_5_2
 L  lead_y_up_1_5_2
 L  lead_y_lo_1_5_2
 L  lead_x_up_1_5_3
 L  lead_x_lo_1_5_3
 L  lead_y_up_1_5_3
 L  lead_y_lo_1_5_3
 L  lead_x_up_1_5_4
 L  lead_x_lo_1_5_4
 L  lead_y_up_1_5_4
 L  lead_y_lo_1_5_4
 L  lead_x_up_1_5_5
 L  lead_x_lo_1_5_5
 L  lead_y_up_1_5_5
 L  lead_y_lo_1_5_5
 L  lead_x_up_1_5_6
 L  lead_x_lo_1_5_6
 L  lead_y_up_1_5_6
 L  lead_y_lo_1_5_6
 L  lead_x_up_1_5_7
 L  lead_x_lo_1_5_7
 L  lead_y_up_1_5_7
 L  lead_y_lo_1_5_7
 L  lead_x_up_1_5_8
 L  lead_x_lo_1_5_8
 L  lead_y_up_1_5_8
 L  lead_y_lo_1_5_8
 L  lead_x_up_1_5_9
 L  lead_x_lo_1_5_9
 L  lead_y_up_1_5_9
 L  lead_y_lo_1_5_9
 L  lead_x_up_1_5_10
 L  lead_x_lo_1_5_10
 L  lead_y_up_1_5_10
 L  lead_y_lo_1_5_10
 L  lead_x_up_1_5_11
 L  lead_x_lo_1_5_11
 L  lead_y_up_1_5_11
 L  lead_y_lo_1_5_11
 L  lead_x_up_1_6_0
 L  lead_x_lo_1_6_0
 L  lead_y_up_1_6_0
 L  lead_y_lo_1_6_0
 L  lead_x_up_1_6_1
 L  lead_x_lo_1_6_1
 L  lead_y_up_1_6_1
 L  lead_y_lo_1_6_1
 L  lead_x_up_1_6_2
 L  lead_x_lo_1_6_2
 L  lead_y_up_1_6_2
 L  lead_y_lo_1_6_2
 L  lead_x_up_1_6_3
 L  lead_x_lo_1_6_3
 L  lead_y_up_1_6_3
 L  lead_y_lo_1_6_3
 L  lead_x_up_1_6_4
 L  lead_x_lo_1_6_4
 L  lead_y_up_1_6_4
 L  lead_y_lo_1_6_4
 L  lead_x_up_1_6_5
 L  lead_x_lo_1_6_5
 L  lead_y_up_1_6_5
 L  lead_y_lo_1_6_5
 L  lead_x_up_1_6_6
 L  lead_x_lo_1_6_6
 L  lead_y_up_1_6_6
 L  lead_y_lo_1_6_6
 L  lead_x_up_1_6_7
 L  lead_x_lo_1_6_7
 L  lead_y_up_1_6_7
 L  lead_y_lo_1_6_7
 L  lead_x_up_1_6_8
 L  lead_x_lo_1_6_8
 L  lead_y_up_1_6_8
 L  lead_y_lo_1_6_8
 L  lead_x_up_1_6_9
 L  lead_x_lo_1_6_9
 L  lead_y_up_1_6_9
 L  lead_y_lo_1_6_9
 L  lead_x_up_1_6_10
 L  lead_x_lo_1_6_10
 L  lead_y_up_1_6_10
 L  lead_y_lo_1_6_10
 L  lead_x_up_1_6_11
 L  lead_x_lo_1_6_11
 L  lead_y_up_1_6_11
 L  lead_y_lo_1_6_11
 L  lead_x_up_1_7_0
 L  lead_x_lo_1_7_0
 L  lead_y_up_1_7_0
 L  lead_y_lo_1_7_0
 L  lead_x_up_1_7_1
 L  lead_x_lo_1_7_1
 L  lead_y_up_1_7_1
 L  lead_y_lo_1_7_1
 L  lead_x_up_1_7_2
 L  lead_x_lo_1_7_2
 L  lead_y_up_1_7_2
 L  lead_y_lo_1_7_2
 L  lead_x_up_1_7_3
 L  lead_x_lo_1_7_3
 L  lead_y_up_1_7_3
 L  lead_y_lo_1_7_3
 L  lead_x_up_1_7_4
 L  lead_x_lo_1_7_4
 L  lead_y_up_1_7_4
 L  lead_y_lo_1_7_4
 L  lead_x_up_1_7_5
 L  lead_x_lo_1_7_5
 L  lead_y_up_1_7_5
 L  lead_y_lo_1_7_5
 L  lead_x_up_1_7_6
 L  lead_x_lo_1_7_6
 L  lead_y_up_1_7_6
 L  lead_y_lo_1_7_6
 L  lead_x_up_1_7_7
 L  lead_x_lo_1_7_7
 L  lead_y_up_1_7_7
 L  lead_y_lo_1_7_7
 L  lead_x_up_1_7_8
 L  lead_x_lo_1_7_8
 L  lead_y_up_1_7_8
 L  lead_y_lo_1_7_8
 L  lead_x_up_1_7_9
 L  lead_x_lo_1_7_9
 L  lead_y_up_1_7_9
 L  lead_y_lo_1_7_9
 L  lead_x_up_1_7_10
 L  lead_x_lo_1_7_10
 L  lead_y_up_1_7_10
 L  lead_y_lo_1_7_10
 L  lead_x_up_1_7_11
 L  lead_x_lo_1_7_11
 L  lead_y_up_1_7_11
 L  lead_y_lo_1_7_11
 L  lead_x_up_1_8_0
 L  lead_x_lo_1_8_0
 L  lead_y_up_1_8_0
 L  lead_y_lo_1_8_0
 L  lead_x_up_1_8_1
 L  lead_x_lo_1_8_1
 L  lead_y_up_1_8_1
 L  lead_y_lo_1_8_1
 L  lead_x_up_1_8_2
 L  lead_x_lo_1_8_2
 L  lead_y_up_1_8_2
 L  lead_y_lo_1_8_2
 L  lead_x_up_1_8_3
 L  lead_x_lo_1_8_3
 L  lead_y_up_1_8_3
 L  lead_y_lo_1_8_3
 L  lead_x_up_1_8_4
 L  lead_x_lo_1_8_4
 L  lead_y_up_1_8_4
 L  lead_y_lo_1_8_4
 L  lead_x_up_1_8_5
 L  lead_x_lo_1_8_5
 L  lead_y_up_1_8_5
 L  lead_y_lo_1_8_5
 L  lead_x_up_1_8_6
 L  lead_x_lo_1_8_6
 L  lead_y_up_1_8_6
 L  lead_y_lo_1_8_6
 L  lead_x_up_1_8_7
 L  lead_x_lo_1_8_7
 L  lead_y_up_1_8_7
 L  lead_y_lo_1_8_7
 L  lead_x_up_1_8_8
 L  lead_x_lo_1_8_8
 L  lead_y_up_1_8_8
 L  lead_y_lo_1_8_8
 L  lead_x_up_1_8_9
 L  lead_x_lo_1_8_9
 L  lead_y_up_1_8_9
 L  lead_y_lo_1_8_9
 L  lead_x_up_1_8_10
 L  lead_x_lo_1_8_10
 L  lead_y_up_1_8_10
 L  lead_y_lo_1_8_10
 L  lead_x_up_1_8_11
 L  lead_x_lo_1_8_11
 L  lead_y_up_1_8_11
 L  lead_y_lo_1_8_11
 L  lead_x_up_1_9_0
 L  lead_x_lo_1_9_0
 L  lead_y_up_1_9_0
 L  lead_y_lo_1_9_0
 L  lead_x_up_1_9_1
 L  lead_x_lo_1_9_1
 L  lead_y_up_1_9_1
 L  lead_y_lo_1_9_1
 L  lead_x_up_1_9_2
 L  lead_x_lo_1_9_2
 L  lead_y_up_1_9_2
 L  lead_y_lo_1_9_2
 L  lead_x_up_1_9_3
 L  lead_x_lo_1_9_3
 L  lead_y_up_1_9_3
 L  lead_y_lo_1_9_3
 L  lead_x_up_1_9_4
 L  lead_x_lo_1_9_4
 L  lead_y_up_1_9_4
 L  lead_y_lo_1_9_4
 L  lead_x_up_1_9_5
 L  lead_x_lo_1_9_5
 L  lead_y_up_1_9_5
 L  lead_y_lo_1_9_5
 L  lead_x_up_1_9_6
 L  lead_x_lo_1_9_6
 L  lead_y_up_1_9_6
 L  lead_y_lo_1_9_6
 L  lead_x_up_1_9_7
 L  lead_x_lo_1_9_7
 L  lead_y_up_1_9_7
 L  lead_y_lo_1_9_7
 L  lead_x_up_1_9_8
 L  lead_x_lo_1_9_8
 L  lead_y_up_1_9_8
 L  lead_y_lo_1_9_8
 L  lead_x_up_1_9_9
 L  lead_x_lo_1_9_9
 L  lead_y_up_1_9_9
 L  lead_y_lo_1_9_9
 L  lead_x_up_1_9_10
 L  lead_x_lo_1_9_10
 L  lead_y_up_1_9_10
 L  lead_y_lo_1_9_10
 L  lead_x_up_1_9_11
 L  lead_x_lo_1_9_11
 L  lead_y_up_1_9_11
 L  lead_y_lo_1_9_11
 L  lead_x_up_1_10_0
 L  lead_x_lo_1_10_0
 L  lead_y_up_1_10_0
 L  lead_y_lo_1_10_0
 L  lead_x_up_1_10_1
 L  lead_x_lo_1_10_1
 L  lead_y_up_1_10_1
 L  lead_y_lo_1_10_1
 L  lead_x_up_1_10_2
 L  lead_x_lo_1_10_2
 L  lead_y_up_1_10_2
 L  lead_y_lo_1_10_2
 L  lead_x_up_1_10_3
 L  lead_x_lo_1_10_3
 L  lead_y_up_1_10_3
 L  lead_y_lo_1_10_3
 L  lead_x_up_1_10_4
 L  lead_x_lo_1_10_4
 L  lead_y_up_1_10_4
 L  lead_y_lo_1_10_4
 L  lead_x_up_1_10_5
 L  lead_x_lo_1_10_5
 L  lead_y_up_1_10_5
 L  lead_y_lo_1_10_5
 L  lead_x_up_1_10_6
 L  lead_x_lo_1_10_6
 L  lead_y_up_1_10_6
 L  lead_y_lo_1_10_6
 L  lead_x_up_1_10_7
 L  lead_x_lo_1_10_7
 L  lead_y_up_1_10_7
 L  lead_y_lo_1_10_7
 L  lead_x_up_1_10_8
 L  lead_x_lo_1_10_8
 L  lead_y_up_1_10_8
 L  lead_y_lo_1_10_8
 L  lead_x_up_1_10_9
 L  lead_x_lo_1_10_9
 L  lead_y_up_1_10_9
 L  lead_y_lo_1_10_9
 L  lead_x_up_1_10_10
 L  lead_x_lo_1_10_10
 L  lead_y_up_1_10_10
 L  lead_y_lo_1_10_10
 L  lead_x_up_1_10_11
 L  lead_x_lo_1_10_11
 L  lead_y_up_1_10_11
 L  lead_y_lo_1_10_11
 L  lead_x_up_1_11_0
 L  lead_x_lo_1_11_0
 L  lead_y_up_1_11_0
 L  lead_y_lo_1_11_0
 L  lead_x_up_1_11_1
 L  lead_x_lo_1_11_1
 L  lead_y_up_1_11_1
 L  lead_y_lo_1_11_1
 L  lead_x_up_1_11_2
 L  lead_x_lo_1_11_2
 L  lead_y_up_1_11_2
 L  lead_y_lo_1_11_2
 L  lead_x_up_1_11_3
 L  lead_x_lo_1_11_3
 L  lead_y_up_1_11_3
 L  lead_y_lo_1_11_3
 L  lead_x_up_1_11_4
 L  lead_x_lo_1_11_4
 L  lead_y_up_1_11_4
 L  lead_y_lo_1_11_4
 L  lead_x_up_1_11_5
 L  lead_x_lo_1_11_5
 L  lead_y_up_1_11_5
 L  lead_y_lo_1_11_5
 L  lead_x_up_1_11_6
 L  lead_x_lo_1_11_6
 L  lead_y_up_1_11_6
 L  lead_y_lo_1_11_6
 L  lead_x_up_1_11_7
 L  lead_x_lo_1_11_7
 L  lead_y_up_1_11_7
 L  lead_y_lo_1_11_7
 L  lead_x_up_1_11_8
 L  lead_x_lo_1_11_8
 L  lead_y_up_1_11_8
 L  lead_y_lo_1_11_8
 L  lead_x_up_1_11_9
 L  lead_x_lo_1_11_9
 L  lead_y_up_1_11_9
 L  lead_y_lo_1_11_9
 L  lead_x_up_1_11_10
 L  lead_x_lo_1_11_10
 L  lead_y_up_1_11_10
 L  lead_y_lo_1_11_10
 L  lead_x_up_1_11_11
 L  lead_x_lo_1_11_11
 L  lead_y_up_1_11_11
 L  lead_y_lo_1_11_11
 E  flow_out_0_0_8
 E  flow_in_0_0_0
 E  flow_in_0_0_1
 E  flow_in_0_0_2
 E  flow_in_0_0_3
 E  flow_in_0_0_4
 E  flow_in_0_0_5
 E  flow_in_0_0_6
 E  flow_in_0_0_7
 E  flow_in_0_0_8
 E  flow_in_0_0_9
 E  flow_in_0_0_10
 E  flow_in_0_0_11
 E  flow_cost_0_0
 E  flow_out_0_1_0
 E  flow_out_0_1_1
 E  flow_out_0_1_2
 E  flow_out_0_1_3
 E  flow_out_0_1_4
 E  flow_out_0_1_5
 E  flow_out_0_1_6
 E  flow_out_0_1_7
 E  flow_out_0_1_8
 E  flow_out_0_1_9
 E  flow_out_0_1_10
 E  flow_out_0_1_11
 E  flow_in_0_1_0
 E  flow_in_0_1_1
 E  flow_in_0_1_2
 E  flow_in_0_1_3
 E  flow_in_0_1_4
 E  flow_in_0_1_5
 E  flow_in_0_1_6
 E  flow_in_0_1_7
 E  flow_in_0_1_8
 E  flow_in_0_1_9
 E  flow_in_0_1_10
 E  flow_in_0_1_11
 E  flow_cost_0_1
 E  flow_out_0_2_0
 E  flow_out_0_2_1
 E  flow_out_0_2_2
 E  flow_out_0_2_3
 E  flow_out_0_2_4
 E  flow_out_0_2_5
 E  flow_out_0_2_6
 E  flow_out_0_2_7
 E  flow_out_0_2_8
 E  flow_out_0_2_9
 E  flow_out_0_2_10
 E  flow_out_0_2_11
 E  flow_in_0_2_0
 E  flow_in_0_2_1
 E  flow_in_0_2_2
 E  flow_in_0_2_3
 E  flow_in_0_2_4
 E  flow_in_0_2_5
 E  flow_in_0_2_6
 E  flow_in_0_2_7
 E  flow_in_0_2_8
 E  flow_in_0_2_9
 E  flow_in_0_2_10
 E  flow_in_0_2_11
 E  flow_cost_0_2
 E  flow_out_0_3_0
 E  flow_out_0_3_1
 E  flow_out_0_3_2
 E  flow_out_0_3_3
 E  flow_out_0_3_4
 E  flow_out_0_3_5
 E  flow_out_0_3_6
 E  flow_out_0_3_7
 E  flow_out_0_3_8
 E  flow_out_0_3_9
 E  flow_out_0_3_10
 E  flow_out_0_3_11
 E  flow_in_0_3_0
 E  flow_in_0_3_1
 E  flow_in_0_3_2
 E  flow_in_0_3_3
 E  flow_in_0_3_4
 E  flow_in_0_3_5
 E  flow_in_0_3_6
 E  flow_in_0_3_7
 E  flow_in_0_3_8
 E  flow_in_0_3_9
 E  flow_in_0_3_10
 E  flow_in_0_3_11
 E  flow_cost_0_3
 E  flow_out_0_4_0
 E  flow_out_0_4_1
 E  flow_out_0_4_2
 E  flow_out_0_4_3
 E  flow_out_0_4_4
 E  flow_out_0_4_5
 E  flow_out_0_4_6
 E  flow_out_0_4_7
 E  flow_out_0_4_8
 E  flow_out_0_4_9
 E  flow_out_0_4_10
 E  flow_out_0_4_11
 E  flow_in_0_4_0
 E  flow_in_0_4_1
 E  flow_in_0_4_2
 E  flow_in_0_4_3
 E  flow_in_0_4_4
 E  flow_in_0_4_5
 E  flow_in_0_4_6
 E  flow_in_0_4_7
 E  flow_in_0_4_8
 E  flow_in_0_4_9
 E  flow_in_0_4_10
 E  flow_in_0_4_11
 E  flow_cost_0_4
 E  flow_out_0_5_0
 E  flow_out_0_5_1
 E  flow_out_0_5_2
 E  flow_out_0_5_3
 E  flow_out_0_5_4
 E  flow_out_0_5_5
 E  flow_out_0_5_6
 E  flow_out_0_5_7
 E  flow_out_0_5_8
 E  flow_out_0_5_9
 E  flow_out_0_5_10
 E  flow_out_0_5_11
 E  flow_in_0_5_0
 E  flow_in_0_5_1
 E  flow_in_0_5_2
 E  flow_in_0_5_3
 E  flow_in_0_5_4
 E  flow_in_0_5_5
 E  flow_in_0_5_6
 E  flow_in_0_5_7
 E  flow_in_0_5_8
 E  flow_in_0_5_9
 E  flow_in_0_5_10
 E  flow_in_0_5_11
 E  flow_cost_0_5
 E  flow_out_0_6_0
 E  flow_out_0_6_1
 E  flow_out_0_6_2
 E  flow_out_0_6_3
 E  flow_out_0_6_4
 E  flow_out_0_6_5
 E  flow_out_0_6_6
 E  flow_out_0_6_7
 E  flow_out_0_6_8
 E  flow_out_0_6_9
 E  flow_out_0_6_10
 E  flow_out_0_6_11
 E  flow_in_0_6_0
 E  flow_in_0_6_1
 E  flow_in_0_6_2
 E  flow_in_0_6_3
 E  flow_in_0_6_4
 E  flow_in_0_6_5
 E  flow_in_0_6_6
 E  flow_in_0_6_7
 E  flow_in_0_6_8
 E  flow_in_0_6_9
 E  flow_in_0_6_10
 E  flow_in_0_6_11
 E  flow_cost_0_6
 E  flow_out_0_7_0
 E  flow_out_0_7_1
 E  flow_out_0_7_2
 E  flow_out_0_7_3
 E  flow_out_0_7_4
 E  flow_out_0_7_5
 E  flow_out_0_7_6
 E  flow_out_0_7_7
 E  flow_out_0_7_8
 E  flow_out_0_7_9
 E  flow_out_0_7_10
 E  flow_out_0_7_11
 E  flow_in_0_7_0
 E  flow_in_0_7_1
 E  flow_in_0_7_2
 E  flow_in_0_7_3
 E  flow_in_0_7_4
 E  flow_in_0_7_5
 E  flow_in_0_7_6
 E  flow_in_0_7_7
 E  flow_in_0_7_8
 E  flow_in_0_7_9
 E  flow_in_0_7_10
 E  flow_in_0_7_11
 E  flow_cost_0_7
 E  flow_out_0_8_0
 E  flow_out_0_8_1
 E  flow_out_0_8_2
 E  flow_out_0_8_3
 E  flow_out_0_8_4
 E  flow_out_0_8_5
 E  flow_out_0_8_6
 E  flow_out_0_8_7
 E  flow_out_0_8_8
 E  flow_out_0_8_9
 E  flow_out_0_8_10
 E  flow_out_0_8_11
 E  flow_in_0_8_0
 E  flow_in_0_8_1
 E  flow_in_0_8_2
 E  flow_in_0_8_3
 E  flow_in_0_8_4
 E  flow_in_0_8_5
 E  flow_in_0_8_6
 E  flow_in_0_8_7
 E  flow_in_0_8_8
 E  flow_in_0_8_9
 E  flow_in_0_8_10
 E  flow_in_0_8_11
 E  flow_cost_0_8
 E  flow_out_0_9_0
 E  flow_out_0_9_1
 E  flow_out_0_9_2
 E  flow_out_0_9_3
 E  flow_out_0_9_4
 E  flow_out_0_9_5
 E  flow_out_0_9_6
 E  flow_out_0_9_7
 E  flow_out_0_9_8
 E  flow_out_0_9_9
 E  flow_out_0_9_10
 E  flow_out_0_9_11
 E  flow_in_0_9_0
 E  flow_in_0_9_1
 E  flow_in_0_9_2
 E  flow_in_0_9_3
 E  flow_in_0_9_4
 E  flow_in_0_9_5
 E  flow_in_0_9_6
 E  flow_in_0_9_7
 E  flow_in_0_9_8
 E  flow_in_0_9_9
 E  flow_in_0_9_10
 E  flow_in_0_9_11
 E  flow_cost_0_9
 E  flow_out_0_10_0
 E  flow_out_0_10_1
 E  flow_out_0_10_2
 E  flow_out_0_10_3
 E  flow_out_0_10_4
 E  flow_out_0_10_5
 E  flow_out_0_10_6
 E  flow_out_0_10_7
 E  flow_out_0_10_8
 E  flow_out_0_10_9
 E  flow_out_0_10_10
 E  flow_out_0_10_11
 E  flow_in_0_10_0
 E  flow_in_0_10_1
 E  flow_in_0_10_2
 E  flow_in_0_10_3
 E  flow_in_0_10_4
 E  flow_in_0_10_5
 E  flow_in_0_10_6
 E  flow_in_0_10_7
 E  flow_in_0_10_8
 E  flow_in_0_10_9
 E  flow_in_0_10_10
 E  flow_in_0_10_11
 E  flow_cost_0_10
 E  flow_out_0_11_0
 E  flow_out_0_11_1
 E  flow_out_0_11_2
 E  flow_out_0_11_3
 E  flow_out_0_11_4
 E  flow_out_0_11_5
 E  flow_out_0_11_6
 E  flow_out_0_11_7
 E  flow_out_0_11_8
 E  flow_out_0_11_9
 E  flow_out_0_11_10
 E  flow_out_0_11_11
 E  flow_in_0_11_0
 E  flow_in_0_11_1
 E  flow_in_0_11_2
 E  flow_in_0_11_3
 E  flow_in_0_11_4
 E  flow_in_0_11_5
 E  flow_in_0_11_6
 E  flow_in_0_11_7
 E  flow_in_0_11_8
 E  flow_in_0_11_9
 E  flow_in_0_11_10
 E  flow_in_0_11_11
 E  flow_cost_0_11
 E  flow_out_1_0_7
 E  flow_in_1_0_0
 E  flow_in_1_0_1
 E  flow_in_1_0_2
 E  flow_in_1_0_3
 E  flow_in_1_0_4
 E  flow_in_1_0_5
 E  flow_in_1_0_6
 E  flow_in_1_0_7
 E  flow_in_1_0_8
 E  flow_in_1_0_9
 E  flow_in_1_0_10
 E  flow_in_1_0_11
 E  flow_cost_1_0
 E  flow_out_1_1_0
 E  flow_out_1_1_1
 E  flow_out_1_1_2
 E  flow_out_1_1_3
 E  flow_out_1_1_4
 E  flow_out_1_1_5
 E  flow_out_1_1_6
 E  flow_out_1_1_7
 E  flow_out_1_1_8
 E  flow_out_1_1_9
 E  flow_out_1_1_10
 E  flow_out_1_1_11
 E  flow_in_1_1_0
 E  flow_in_1_1_1
 E  flow_in_1_1_2
 E  flow_in_1_1_3
 E  flow_in_1_1_4
 E  flow_in_1_1_5
 E  flow_in_1_1_6
 E  flow_in_1_1_7
 E  flow_in_1_1_8
 E  flow_in_1_1_9
 E  flow_in_1_1_10
 E  flow_in_1_1_11
 E  flow_cost_1_1
 E  flow_out_1_2_0
 E  flow_out_1_2_1
 E  flow_out_1_2_2
 E  flow_out_1_2_3
 E  flow_out_1_2_4
 E  flow_out_1_2_5
 E  flow_out_1_2_6
 E  flow_out_1_2_7
 E  flow_out_1_2_8
 E  flow_out_1_2_9
 E  flow_out_1_2_10
 E  flow_out_1_2_11
 E  flow_in_1_2_0
 E  flow_in_1_2_1
 E  flow_in_1_2_2
 E  flow_in_1_2_3
 E  flow_in_1_2_4
 E  flow_in_1_2_5
 E  flow_in_1_2_6
 E  flow_in_1_2_7
 E  flow_in_1_2_8
 E  flow_in_1_2_9
 E  flow_in_1_2_10
 E  flow_in_1_2_11
 E  flow_cost_1_2
 E  flow_out_1_3_0
 E  flow_out_1_3_1
 E  flow_out_1_3_2
 E  flow_out_1_3_3
 E  flow_out_1_3_4
 E  flow_out_1_3_5
 E  flow_out_1_3_6
 E  flow_out_1_3_7
 E  flow_out_1_3_8
 E  flow_out_1_3_9
 E  flow_out_1_3_10
 E  flow_out_1_3_11
 E  flow_in_1_3_0
 E  flow_in_1_3_1
 E  flow_in_1_3_2
 E  flow_in_1_3_3
 E  flow_in_1_3_4
 E  flow_in_1_3_5
 E  flow_in_1_3_6
 E  flow_in_1_3_7
 E  flow_in_1_3_8
 E  flow_in_1_3_9
 E  flow_in_1_3_10
 E  flow_in_1_3_11
 E  flow_cost_1_3
 E  flow_out_1_4_0
 E  flow_out_1_4_1
 E  flow_out_1_4_2
 E  flow_out_1_4_3
 E  flow_out_1_4_4
 E  flow_out_1_4_5
 E  flow_out_1_4_6
 E  flow_out_1_4_7
 E  flow_out_1_4_8
 E  flow_out_1_4_9
 E  flow_out_1_4_10
 E  flow_out_1_4_11
 E  flow_in_1_4_0
 E  flow_in_1_4_1
 E  flow_in_1_4_2
 E  flow_in_1_4_3
 E  flow_in_1_4_4
 E  flow_in_1_4_5
 E  flow_in_1_4_6
 E  flow_in_1_4_7
 E  flow_in_1_4_8
 E  flow_in_1_4_9
 E  flow_in_1_4_10
 E  flow_in_1_4_11
 E  flow_cost_1_4
 E  flow_out_1_5_0
 E  flow_out_1_5_1
 E  flow_out_1_5_2
 E  flow_out_1_5_3
 E  flow_out_1_5_4
 E  flow_out_1_5_5
 E  flow_out_1_5_6
 E  flow_out_1_5_7
 E  flow_out_1_5_8
 E  flow_out_1_5_9
 E  flow_out_1_5_10
 E  flow_out_1_5_11
 E  flow_in_1_5_0
 E  flow_in_1_5_1
 E  flow_in_1_5_2
 E  flow_in_1_5_3
 E  flow_in_1_5_4
 E  flow_in_1_5_5
 E  flow_in_1_5_6
 E  flow_in_1_5_7
 E  flow_in_1_5_8
 E  flow_in_1_5_9
 E  flow_in_1_5_10
 E  flow_in_1_5_11
 E  flow_cost_1_5
 E  flow_out_1_6_0
 E  flow_out_1_6_1
 E  flow_out_1_6_2
 E  flow_out_1_6_3
 E  flow_out_1_6_4
 E  flow_out_1_6_5
 E  flow_out_1_6_6
 E  flow_out_1_6_7
 E  flow_out_1_6_8
 E  flow_out_1_6_9
 E  flow_out_1_6_10
 E  flow_out_1_6_11
 E  flow_in_1_6_0
 E  flow_in_1_6_1
 E  flow_in_1_6_2
 E  flow_in_1_6_3
 E  flow_in_1_6_4
 E  flow_in_1_6_5
 E  flow_in_1_6_6
 E  flow_in_1_6_7
 E  flow_in_1_6_8
 E  flow_in_1_6_9
 E  flow_in_1_6_10
 E  flow_in_1_6_11
 E  flow_cost_1_6
 E  flow_out_1_7_0
 E  flow_out_1_7_1
 E  flow_out_1_7_2
 E  flow_out_1_7_3
 E  flow_out_1_7_4
 E  flow_out_1_7_5
 E  flow_out_1_7_6
 E  flow_out_1_7_7
 E  flow_out_1_7_8
 E  flow_out_1_7_9
 E  flow_out_1_7_10
 E  flow_out_1_7_11
 E  flow_in_1_7_0
 E  flow_in_1_7_1
 E  flow_in_1_7_2
 E  flow_in_1_7_3
 E  flow_in_1_7_4
 E  flow_in_1_7_5
 E  flow_in_1_7_6
 E  flow_in_1_7_7
 E  flow_in_1_7_8
 E  flow_in_1_7_9
 E  flow_in_1_7_10
 E  flow_in_1_7_11
 E  flow_cost_1_7
 E  flow_out_1_8_0
 E  flow_out_1_8_1
 E  flow_out_1_8_2
 E  flow_out_1_8_3
 E  flow_out_1_8_4
 E  flow_out_1_8_5
 E  flow_out_1_8_6
 E  flow_out_1_8_7
 E  flow_out_1_8_8
 E  flow_out_1_8_9
 E  flow_out_1_8_10
 E  flow_out_1_8_11
 E  flow_in_1_8_0
 E  flow_in_1_8_1
 E  flow_in_1_8_2
 E  flow_in_1_8_3
 E  flow_in_1_8_4
 E  flow_in_1_8_5
 E  flow_in_1_8_6
 E  flow_in_1_8_7
 E  flow_in_1_8_8
 E  flow_in_1_8_9
 E  flow_in_1_8_10
 E  flow_in_1_8_11
 E  flow_cost_1_8
 E  flow_out_1_9_0
 E  flow_out_1_9_1
 E  flow_out_1_9_2
 E  flow_out_1_9_3
 E  flow_out_1_9_4
 E  flow_out_1_9_5
 E  flow_out_1_9_6
 E  flow_out_1_9_7
 E  flow_out_1_9_8
 E  flow_out_1_9_9
 E  flow_out_1_9_10
 E  flow_out_1_9_11
 E  flow_in_1_9_0
 E  flow_in_1_9_1
 E  flow_in_1_9_2
 E  flow_in_1_9_3
 E  flow_in_1_9_4
 E  flow_in_1_9_5
 E  flow_in_1_9_6
 E  flow_in_1_9_7
 E  flow_in_1_9_8
 E  flow_in_1_9_9
 E  flow_in_1_9_10
 E  flow_in_1_9_11
 E  flow_cost_1_9
 E  flow_out_1_10_0
 E  flow_out_1_10_1
 E  flow_out_1_10_2
 E  flow_out_1_10_3
 E  flow_out_1_10_4
 E  flow_out_1_10_5
 E  flow_out_1_10_6
 E  flow_out_1_10_7
 E  flow_out_1_10_8
 E  flow_out_1_10_9
 E  flow_out_1_10_10
 E  flow_out_1_10_11
 E  flow_in_1_10_0
 E  flow_in_1_10_1
 E  flow_in_1_10_2
 E  flow_in_1_10_3
 E  flow_in_1_10_4
 E  flow_in_1_10_5
 E  flow_in_1_10_6
 E  flow_in_1_10_7
 E  flow_in_1_10_8
 E  flow_in_1_10_9
 E  flow_in_1_10_10
 E  flow_in_1_10_11
 E  flow_cost_1_10
 E  flow_out_1_11_0
 E  flow_out_1_11_1
 E  flow_out_1_11_2
 E  flow_out_1_11_3
 E  flow_out_1_11_4
 E  flow_out_1_11_5
 E  flow_out_1_11_6
 E  flow_out_1_11_7
 E  flow_out_1_11_8
 E  flow_out_1_11_9
 E  flow_out_1_11_10
 E  flow_out_1_11_11
 E  flow_in_1_11_0
 E  flow_in_1_11_1
 E  flow_in_1_11_2
 E  flow_in_1_11_3
 E  flow_in_1_11_4
 E  flow_in_1_11_5
 E  flow_in_1_11_6
 E  flow_in_1_11_7
 E  flow_in_1_11_8
 E  flow_in_1_11_9
 E  flow_in_1_11_10
 E  flow_in_1_11_11
 E  flow_cost_1_11
 E  indeg_1_0
 E  outdeg_0_0
 E  indeg_1_1
 E  outdeg_0_1
 E  indeg_1_2
 E  outdeg_0_2
 E  indeg_1_3
 E  outdeg_0_3
 E  indeg_1_4
 E  outdeg_0_4
 E  indeg_1_5
 E  outdeg_0_5
 E  indeg_1_6
 E  outdeg_0_6
 E  indeg_1_7
 E  outdeg_0_7
 E  indeg_1_8
 E  outdeg_0_8
 E  indeg_1_9
 E  outdeg_0_9
 E  indeg_1_10
 E  outdeg_0_10
 E  indeg_1_11
 E  outdeg_0_11
 E  indeg_1_12
 E  outdeg_0_12
 L  cone_0_1_1_0_0
 L  cone_0_1_1_0_5
 L  cone_0_1_1_1_0
 L  cone_0_1_1_1_5
 L  cone_0_1_1_2_0
 L  cone_0_1_1_2_5
 L  cone_0_1_1_3_0
 L  cone_0_1_1_3_5
 L  cone_0_1_1_4_0
 L  cone_0_1_1_4_5
 L  cone_0_1_1_5_0
 L  cone_0_1_1_5_5
 L  cone_0_1_1_6_0
 L  cone_0_1_1_6_4
 L  cone_0_1_1_6_5
 L  cone_0_1_1_7_0
 L  cone_0_1_1_7_2
 L  cone_0_1_1_7_3
 L  cone_0_1_1_7_4
 L  cone_0_1_1_7_5
 L  cone_0_1_1_8_0
 L  cone_0_1_1_8_1
 L  cone_0_1_1_8_2
 L  cone_0_1_1_8_3
 L  cone_0_1_1_8_5
 L  cone_0_1_1_9_0
 L  cone_0_1_1_9_1
 L  cone_0_1_1_9_5
 L  cone_0_1_1_10_0
 L  cone_0_1_1_10_5
 L  cone_0_1_1_11_0
 L  cone_0_1_1_11_5
 L  cone_0_1_2_0_0
 L  cone_0_1_2_0_5
 L  cone_0_1_2_1_0
 L  cone_0_1_2_1_5
 L  cone_0_1_2_2_0
 L  cone_0_1_2_2_5
 L  cone_0_1_2_3_0
 L  cone_0_1_2_3_5
 L  cone_0_1_2_4_0
 L  cone_0_1_2_4_5
 L  cone_0_1_2_5_0
 L  cone_0_1_2_5_5
 L  cone_0_1_2_6_0
 L  cone_0_1_2_6_4
 L  cone_0_1_2_6_5
 L  cone_0_1_2_7_0
 L  cone_0_1_2_7_2
 L  cone_0_1_2_7_3
 L  cone_0_1_2_7_4
 L  cone_0_1_2_7_5
 L  cone_0_1_2_8_0
 L  cone_0_1_2_8_1
 L  cone_0_1_2_8_2
 L  cone_0_1_2_8_3
 L  cone_0_1_2_8_5
 L  cone_0_1_2_9_0
 L  cone_0_1_2_9_1
 L  cone_0_1_2_9_5
 L  cone_0_1_2_10_0
 L  cone_0_1_2_10_5
 L  cone_0_1_2_11_0
 L  cone_0_1_2_11_5
 L  cone_0_1_3_0_0
 L  cone_0_1_3_0_5
 L  cone_0_1_3_1_0
 L  cone_0_1_3_1_5
 L  cone_0_1_3_2_0
 L  cone_0_1_3_2_5
 L  cone_0_1_3_3_0
 L  cone_0_1_3_3_5
 L  cone_0_1_3_4_0
 L  cone_0_1_3_4_5
 L  cone_0_1_3_5_0
 L  cone_0_1_3_5_5
 L  cone_0_1_3_6_0
 L  cone_0_1_3_6_4
 L  cone_0_1_3_6_5
 L  cone_0_1_3_7_0
 L  cone_0_1_3_7_2
 L  cone_0_1_3_7_3
 L  cone_0_1_3_7_4
 L  cone_0_1_3_7_5
 L  cone_0_1_3_8_0
 L  cone_0_1_3_8_1
 L  cone_0_1_3_8_2
 L  cone_0_1_3_8_3
 L  cone_0_1_3_8_5
 L  cone_0_1_3_9_0
 L  cone_0_1_3_9_1
 L  cone_0_1_3_9_5
 L  cone_0_1_3_10_0
 L  cone_0_1_3_10_5
 L  cone_0_1_3_11_0
 L  cone_0_1_3_11_5
 L  cone_0_1_4_0_0
 L  cone_0_1_4_0_5
 L  cone_0_1_4_1_0
 L  cone_0_1_4_1_5
 L  cone_0_1_4_2_0
 L  cone_0_1_4_2_5
 L  cone_0_1_4_3_0
 L  cone_0_1_4_3_5
 L  cone_0_1_4_4_0
 L  cone_0_1_4_4_5
 L  cone_0_1_4_5_0
 L  cone_0_1_4_5_5
 L  cone_0_1_4_6_0
 L  cone_0_1_4_6_4
 L  cone_0_1_4_6_5
 L  cone_0_1_4_7_0
 L  cone_0_1_4_7_2
 L  cone_0_1_4_7_3
 L  cone_0_1_4_7_4
 L  cone_0_1_4_7_5
 L  cone_0_1_4_8_0
 L  cone_0_1_4_8_1
 L  cone_0_1_4_8_2
 L  cone_0_1_4_8_3
 L  cone_0_1_4_8_5
 L  cone_0_1_4_9_0
 L  cone_0_1_4_9_1
 L  cone_0_1_4_9_5
 L  cone_0_1_4_10_0
 L  cone_0_1_4_10_5
 L  cone_0_1_4_11_0
 L  cone_0_1_4_11_5
 L  cone_0_1_5_0_0
 L  cone_0_1_5_0_5
 L  cone_0_1_5_1_0
 L  cone_0_1_5_1_5
 L  cone_0_1_5_2_0
 L  cone_0_1_5_2_5
 L  cone_0_1_5_3_0
 L  cone_0_1_5_3_5
 L  cone_0_1_5_4_0
 L  cone_0_1_5_4_5
 L  cone_0_1_5_5_0
 L  cone_0_1_5_5_5
 L  cone_0_1_5_6_0
 L  cone_0_1_5_6_4
 L  cone_0_1_5_6_5
 L  cone_0_1_5_7_0
 L  cone_0_1_5_7_2
 L  cone_0_1_5_7_3
 L  cone_0_1_5_7_4
 L  cone_0_1_5_7_5
 L  cone_0_1_5_8_0
 L  cone_0_1_5_8_1
 L  cone_0_1_5_8_2
 L  cone_0_1_5_8_3
 L  cone_0_1_5_8_5
 L  cone_0_1_5_9_0
 L  cone_0_1_5_9_1
 L  cone_0_1_5_9_5
 L  cone_0_1_5_10_0
 L  cone_0_1_5_10_5
 L  cone_0_1_5_11_0
 L  cone_0_1_5_11_5
 L  cone_0_1_6_0_0
 L  cone_0_1_6_0_5
 L  cone_0_1_6_1_0
 L  cone_0_1_6_1_5
 L  cone_0_1_6_2_0
 L  cone_0_1_6_2_5
 L  cone_0_1_6_3_0
 L  cone_0_1_6_3_5
 L  cone_0_1_6_4_0
 L  cone_0_1_6_4_5
 L  cone_0_1_6_5_0
 L  cone_0_1_6_5_5
 L  cone_0_1_6_6_0
 L  cone_0_1_6_6_4
 L  cone_0_1_6_6_5
 L  cone_0_1_6_7_0
 L  cone_0_1_6_7_2
 L  cone_0_1_6_7_3
 L  cone_0_1_6_7_4
 L  cone_0_1_6_7_5
 L  cone_0_1_6_8_0
 L  cone_0_1_6_8_1
 L  cone_0_1_6_8_2
 L  cone_0_1_6_8_3
 L  cone_0_1_6_8_5
 L  cone_0_1_6_9_0
 L  cone_0_1_6_9_1
 L  cone_0_1_6_9_5
 L  cone_0_1_6_10_0
 L  cone_0_1_6_10_5
 L  cone_0_1_6_11_0
 L  cone_0_1_6_11_5
 L  cone_0_1_7_0_0
 L  cone_0_1_7_0_5
 L  cone_0_1_7_1_0
 L  cone_0_1_7_1_5
 L  cone_0_1_7_2_0
 L  cone_0_1_7_2_5
 L  cone_0_1_7_3_0
 L  cone_0_1_7_3_5
 L  cone_0_1_7_4_0
 L  cone_0_1_7_4_5
 L  cone_0_1_7_5_0
 L  cone_0_1_7_5_5
 L  cone_0_1_7_6_0
 L  cone_0_1_7_6_4
 L  cone_0_1_7_6_5
 L  cone_0_1_7_7_0
 L  cone_0_1_7_7_2
 L  cone_0_1_7_7_3
 L  cone_0_1_7_7_4
 L  cone_0_1_7_7_5
 L  cone_0_1_7_8_0
 L  cone_0_1_7_8_1
 L  cone_0_1_7_8_2
 L  cone_0_1_7_8_3
 L  cone_0_1_7_8_5
 L  cone_0_1_7_9_0
 L  cone_0_1_7_9_1
 L  cone_0_1_7_9_5
 L  cone_0_1_7_10_0
 L  cone_0_1_7_10_5
 L  cone_0_1_7_11_0
 L  cone_0_1_7_11_5
 L  cone_0_1_8_0_0
 L  cone_0_1_8_0_5
 L  cone_0_1_8_1_0
 L  cone_0_1_8_1_5
 L  cone_0_1_8_2_0
 L  cone_0_1_8_2_5
 L  cone_0_1_8_3_0
 L  cone_0_1_8_3_5
 L  cone_0_1_8_4_0
 L  cone_0_1_8_4_5
 L  cone_0_1_8_5_0
 L  cone_0_1_8_5_5
 L  cone_0_1_8_6_0
 L  cone_0_1_8_6_4
 L  cone_0_1_8_6_5
 L  cone_0_1_8_7_0
 L  cone_0_1_8_7_2
 L  cone_0_1_8_7_3
 L  cone_0_1_8_7_4
 L  cone_0_1_8_7_5
 L  cone_0_1_8_8_0
 L  cone_0_1_8_8_1
 L  cone_0_1_8_8_2
 L  cone_0_1_8_8_3
 L  cone_0_1_8_8_5
 L  cone_0_1_8_9_0
 L  cone_0_1_8_9_1
 L  cone_0_1_8_9_5
 L  cone_0_1_8_10_0
 L  cone_0_1_8_10_5
 L  cone_0_1_8_11_0
 L  cone_0_1_8_11_5
 L  cone_0_1_9_0_0
 L  cone_0_1_9_0_5
 L  cone_0_1_9_1_0
 L  cone_0_1_9_1_5
 L  cone_0_1_9_2_0
 L  cone_0_1_9_2_5
 L  cone_0_1_9_3_0
 L  cone_0_1_9_3_5
 L  cone_0_1_9_4_0
 L  cone_0_1_9_4_5
 L  cone_0_1_9_5_0
 L  cone_0_1_9_5_5
 L  cone_0_1_9_6_0
 L  cone_0_1_9_6_4
 L  cone_0_1_9_6_5
 L  cone_0_1_9_7_0
 L  cone_0_1_9_7_2
 L  cone_0_1_9_7_3
 L  cone_0_1_9_7_4
 L  cone_0_1_9_7_5
 L  cone_0_1_9_8_0
 L  cone_0_1_9_8_1
 L  cone_0_1_9_8_2
 L  cone_0_1_9_8_3
 L  cone_0_1_9_8_5
 L  cone_0_1_9_9_0
 L  cone_0_1_9_9_1
 L  cone_0_1_9_9_5
 L  cone_0_1_9_10_0
 L  cone_0_1_9_10_5
 L  cone_0_1_9_11_0
 L  cone_0_1_9_11_5
 L  cone_0_1_10_0_0
 L  cone_0_1_10_0_5
 L  cone_0_1_10_1_0
 L  cone_0_1_10_1_5
 L  cone_0_1_10_2_0
 L  cone_0_1_10_2_5
 L  cone_0_1_10_3_0
 L  cone_0_1_10_3_5
 L  cone_0_1_10_4_0
 L  cone_0_1_10_4_5
 L  cone_0_1_10_5_0
 L  cone_0_1_10_5_5
 L  cone_0_1_10_6_0
 L  cone_0_1_10_6_4
 L  cone_0_1_10_6_5
 L  cone_0_1_10_7_0
 L  cone_0_1_10_7_2
 L  cone_0_1_10_7_3
 L  cone_0_1_10_7_4
 L  cone_0_1_10_7_5
 L  cone_0_1_10_8_0
 L  cone_0_1_10_8_1
 L  cone_0_1_10_8_2
 L  cone_0_1_10_8_3
 L  cone_0_1_10_8_5
 L  cone_0_1_10_9_0
 L  cone_0_1_10_9_1
 L  cone_0_1_10_9_5
 L  cone_0_1_10_10_0
 L  cone_0_1_10_10_5
 L  cone_0_1_10_11_0
 L  cone_0_1_10_11_5
 L  cone_0_1_11_0_0
 L  cone_0_1_11_0_5
 L  cone_0_1_11_1_0
 L  cone_0_1_11_1_5
 L  cone_0_1_11_2_0
 L  cone_0_1_11_2_5
 L  cone_0_1_11_3_0
 L  cone_0_1_11_3_5
 L  cone_0_1_11_4_0
 L  cone_0_1_11_4_5
 L  cone_0_1_11_5_0
 L  cone_0_1_11_5_5
 L  cone_0_1_11_6_0
 L  cone_0_1_11_6_4
 L  cone_0_1_11_6_5
 L  cone_0_1_11_7_0
 L  cone_0_1_11_7_2
 L  cone_0_1_11_7_3
 L  cone_0_1_11_7_4
 L  cone_0_1_11_7_5
 L  cone_0_1_11_8_0
 L  cone_0_1_11_8_1
 L  cone_0_1_11_8_2
 L  cone_0_1_11_8_3
 L  cone_0_1_11_8_5
 L  cone_0_1_11_9_0
 L  cone_0_1_11_9_1
 L  cone_0_1_11_9_5
 L  cone_0_1_11_10_0
 L  cone_0_1_11_10_5
 L  cone_0_1_11_11_0
 L  cone_0_1_11_11_5
 L  cone_0_1_12_0_0
 L  cone_0_1_12_0_5
 L  cone_0_1_12_1_0
 L  cone_0_1_12_1_5
 L  cone_0_1_12_2_0
 L  cone_0_1_12_2_5
 L  cone_0_1_12_3_0
 L  cone_0_1_12_3_5
 L  cone_0_1_12_4_0
 L  cone_0_1_12_4_5
 L  cone_0_1_12_5_0
 L  cone_0_1_12_5_5
 L  cone_0_1_12_6_0
 L  cone_0_1_12_6_4
 L  cone_0_1_12_6_5
 L  cone_0_1_12_7_0
 L  cone_0_1_12_7_2
 L  cone_0_1_12_7_3
 L  cone_0_1_12_7_4
 L  cone_0_1_12_7_5
 L  cone_0_1_12_8_0
 L  cone_0_1_12_8_1
 L  cone_0_1_12_8_2
 L  cone_0_1_12_8_3
 L  cone_0_1_12_8_5
 L  cone_0_1_12_9_0
 L  cone_0_1_12_9_1
 L  cone_0_1_12_9_5
 L  cone_0_1_12_10_0
 L  cone_0_1_12_10_5
 L  cone_0_1_12_11_0
 L  cone_0_1_12_11_5
 L  sweep_0_1_0_xp_2
 L  sweep_0_1_0_yp_2
 G  sweep_any_0_1_0
 L  sweep_0_1_1_xp_0
 L  sweep_0_1_1_xp_1
 L  sweep_0_1_1_xp_2
 L  sweep_0_1_1_xn_0
 L  sweep_0_1_1_xn_1
 L  sweep_0_1_1_xn_2
 L  sweep_0_1_1_yp_0
 L  sweep_0_1_1_yp_1
 L  sweep_0_1_1_yp_2
 L  sweep_0_1_1_yn_0
 L  sweep_0_1_1_yn_1
 L  sweep_0_1_1_yn_2
 G  sweep_any_0_1_1
 L  sweep_0_1_2_xp_0
 L  sweep_0_1_2_xp_1
 L  sweep_0_1_2_xp_2
 L  sweep_0_1_2_xn_0
 L  sweep_0_1_2_xn_1
 L  sweep_0_1_2_xn_2
 L  sweep_0_1_2_yp_0
 L  sweep_0_1_2_yp_1
 L  sweep_0_1_2_yp_2
 L  sweep_0_1_2_yn_0
 L  sweep_0_1_2_yn_1
 L  sweep_0_1_2_yn_2
 G  sweep_any_0_1_2
 L  sweep_0_1_3_xp_0
 L  sweep_0_1_3_xp_1
 L  sweep_0_1_3_xp_2
 L  sweep_0_1_3_xn_0
 L  sweep_0_1_3_xn_1
 L  sweep_0_1_3_xn_2
 L  sweep_0_1_3_yp_0
 L  sweep_0_1_3_yp_1
 L  sweep_0_1_3_yp_2
 L  sweep_0_1_3_yn_0
 L  sweep_0_1_3_yn_1
 L  sweep_0_1_3_yn_2
 G  sweep_any_0_1_3
 L  sweep_0_1_4_xp_0
 L  sweep_0_1_4_xp_1
 L  sweep_0_1_4_xp_2
 L  sweep_0_1_4_xn_0
 L  sweep_0_1_4_xn_1
 L  sweep_0_1_4_xn_2
 L  sweep_0_1_4_yp_0
 L  sweep_0_1_4_yp_1
 L  sweep_0_1_4_yp_2
 L  sweep_0_1_4_yn_0
 L  sweep_0_1_4_yn_1
 L  sweep_0_1_4_yn_2
 G  sweep_any_0_1_4
 L  sweep_0_1_5_xp_0
 L  sweep_0_1_5_xp_1
 L  sweep_0_1_5_xp_2
 L  sweep_0_1_5_xn_0
 L  sweep_0_1_5_xn_1
 L  sweep_0_1_5_xn_2
 L  sweep_0_1_5_yp_0
 L  sweep_0_1_5_yp_1
 L  sweep_0_1_5_yp_2
 L  sweep_0_1_5_yn_0
 L  sweep_0_1_5_yn_1
 L  sweep_0_1_5_yn_2
 G  sweep_any_0_1_5
 L  sweep_0_1_6_xp_0
 L  sweep_0_1_6_xp_1
 L  sweep_0_1_6_xp_2
 L  sweep_0_1_6_xn_0
 L  sweep_0_1_6_xn_1
 L  sweep_0_1_6_xn_2
 L  sweep_0_1_6_yp_0
 L  sweep_0_1_6_yp_1
 L  sweep_0_1_6_yp_2
 L  sweep_0_1_6_yn_0
 L  sweep_0_1_6_yn_1
 L  sweep_0_1_6_yn_2
 G  sweep_any_0_1_6
 L  sweep_0_1_7_xp_0
 L  sweep_0_1_7_xp_1
 L  sweep_0_1_7_xp_2
 L  sweep_0_1_7_xn_0
 L  sweep_0_1_7_xn_1
 L  sweep_0_1_7_xn_2
 L  sweep_0_1_7_yp_0
 L  sweep_0_1_7_yp_1
 L  sweep_0_1_7_yp_2
 L  sweep_0_1_7_yn_0
 L  sweep_0_1_7_yn_1
 L  sweep_0_1_7_yn_2
 G  sweep_any_0_1_7
 L  sweep_0_1_8_xp_0
 L  sweep_0_1_8_xp_1
 L  sweep_0_1_8_xp_2
 L  sweep_0_1_8_xn_0
 L  sweep_0_1_8_xn_1
 L  sweep_0_1_8_xn_2
 L  sweep_0_1_8_yp_0
 L  sweep_0_1_8_yp_1
 L  sweep_0_1_8_yp_2
 L  sweep_0_1_8_yn_0
 L  sweep_0_1_8_yn_1
 L  sweep_0_1_8_yn_2
 G  sweep_any_0_1_8
 L  sweep_0_1_9_xp_0
 L  sweep_0_1_9_xp_1
 L  sweep_0_1_9_xp_2
 L  sweep_0_1_9_xn_0
 L  sweep_0_1_9_xn_1
 L  sweep_0_1_9_xn_2
 L  sweep_0_1_9_yp_0
 L  sweep_0_1_9_yp_1
 L  sweep_0_1_9_yp_2
 L  sweep_0_1_9_yn_0
 L  sweep_0_1_9_yn_1
 L  sweep_0_1_9_yn_2
 G  sweep_any_0_1_9
 L  sweep_0_1_10_xp_0
 L  sweep_0_1_10_xp_1
 L  sweep_0_1_10_xp_2
 L  sweep_0_1_10_xn_0
 L  sweep_0_1_10_xn_1
 L  sweep_0_1_10_xn_2
 L  sweep_0_1_10_yp_0
 L  sweep_0_1_10_yp_1
 L  sweep_0_1_10_yp_2
 L  sweep_0_1_10_yn_0
 L  sweep_0_1_10_yn_1
 L  sweep_0_1_10_yn_2
 G  sweep_any_0_1_10
 L  sweep_0_1_11_xp_0
 L  sweep_0_1_11_xp_1
 L  sweep_0_1_11_xp_2
 L  sweep_0_1_11_xn_0
 L  sweep_0_1_11_xn_1
 L  sweep_0_1_11_xn_2
 L  sweep_0_1_11_yp_0
 L  sweep_0_1_11_yp_1
 L  sweep_0_1_11_yp_2
 L  sweep_0_1_11_yn_0
 L  sweep_0_1_11_yn_1
 L  sweep_0_1_11_yn_2
 G  sweep_any_0_1_11
 L  target_0_1_0
 L  target_0_1_1
 L  target_0_1_2
 L  target_0_1_3
 L  target_0_2_0
 L  target_0_2_1
 L  target_0_2_2
 L  target_0_2_3
 L  target_0_3_0
 L  target_0_3_1
 L  target_0_3_2
 L  target_0_3_3
 L  target_0_4_0
 L  target_0_4_1
 L  target_0_4_2
 L  target_0_4_3
 L  target_0_5_0
 L  target_0_5_1
 L  target_0_5_2
 L  target_0_5_3
 L  target_0_6_0
 L  target_0_6_1
 L  target_0_6_2
 L  target_0_6_3
 L  target_0_7_0
 L  target_0_7_1
 L  target_0_7_2
 L  target_0_7_3
 L  target_0_8_0
 L  target_0_8_1
 L  target_0_8_2
 L  target_0_8_3
 L  target_0_9_0
 L  target_0_9_1
 L  target_0_9_2
 L  target_0_9_3
 L  target_0_10_0
 L  target_0_10_1
 L  target_0_10_2
 L  target_0_10_3
 L  target_0_11_0
 L  target_0_11_1
 L  target_0_11_2
 L  target_0_11_3
 L  target_0_12_0
 L  target_0_12_1
 L  target_0_12_2
 L  target_0_12_3
 E  target_once_0
 G  horizon_0
 L  target_1_2_0
 L  target_1_2_1
 L  target_1_2_2
 L  target_1_2_3
 L  target_1_3_0
 L  target_1_3_1
 L  target_1_3_2
 L  target_1_3_3
 L  target_1_4_0
 L  target_1_4_1
 L  target_1_4_2
 L  target_1_4_3
 L  target_1_5_0
 L  target_1_5_1
 L  target_1_5_2
 L  target_1_5_3
 L  target_1_6_0
 L  target_1_6_1
 L  target_1_6_2
 L  target_1_6_3
 L  target_1_7_0
 L  target_1_7_1
 L  target_1_7_2
 L  target_1_7_3
 L  target_1_8_0
 L  target_1_8_1
 L  target_1_8_2
 L  target_1_8_3
 L  target_1_9_0
 L  target_1_9_1
 L  target_1_9_2
 L  target_1_9_3
 L  target_1_10_0
 L  target_1_10_1
 L  target_1_10_2
 L  target_1_10_3
 L  target_1_11_0
 L  target_1_11_1
 L  target_1_11_2
 L  target_1_11_3
 L  target_1_12_0
 L  target_1_12_1
 L  target_1_12_2
 L  target_1_12_3
 E  target_once_1
 G  horizon_1
 L  target_2_3_0
 L  target_2_3_1
 L  target_2_3_2
 L  target_2_3_3
 L  target_2_4_0
 L  target_2_4_1
 L  target_2_4_2
 L  target_2_4_3
 L  target_2_5_0
 L  target_2_5_1
 L  target_2_5_2
 L  target_2_5_3
 L  target_2_6_0
 L  target_2_6_1
 L  target_2_6_2
 L  target_2_6_3
 L  target_2_7_0
 L  target_2_7_1
 L  target_2_7_2
 L  target_2_7_3
 L  target_2_8_0
 L  target_2_8_1
 L  target_2_8_2
 L  target_2_8_3
 L  target_2_9_0
 L  target_2_9_1
 L  target_2_9_2
 L  target_2_9_3
 L  target_2_10_0
 L  target_2_10_1
 L  target_2_10_2
 L  target_2_10_3
 L  target_2_11_0
 L  target_2_11_1
 L  target_2_11_2
 L  target_2_11_3
 L  target_2_12_0
 L  target_2_12_1
 L  target_2_12_2
 L  target_2_12_3
 E  target_once_2
 G  horizon_2
 G  aabs_p_1_0
 G  aabs_n_1_0
 G  aabs_p_1_1
 G  aabs_n_1_1
 G  aabs_p_1_2
 G  aabs_n_1_2
 G  aabs_p_1_3
 G  aabs_n_1_3
 G  aabs_p_1_4
 G  aabs_n_1_4
 G  aabs_p_1_5
 G  aabs_n_1_5
 G  aabs_p_1_6
 G  aabs_n_1_6
 G  aabs_p_1_7
 G  aabs_n_1_7
 G  aabs_p_1_8
 G  aabs_n_1_8
 G  aabs_p_1_9
 G  aabs_n_1_9
 G  aabs_p_1_10
 G  aabs_n_1_10
 G  aabs_p_1_11
 G  aabs_n_1_11
COLUMNS
    rx_0_0    dx_def_0_0  1
    ry_0_0    dy_def_0_0  1
    xi_0_0    sigma_def_0_0  -4
    xi_0_0    speed_update_0_0  -1
    rx_0_1    dx_def_0_0  -1
    rx_0_1    dx_def_0_1  1
    rx_0_1    cone_0_1_1_0_0  0.4999999999999998
    rx_0_1    cone_0_1_1_0_5  0.4999999999999998
    rx_0_1    cone_0_1_1_1_5  0.8660254037844385
    rx_0_1    cone_0_1_1_2_0  -0.4999999999999999
    rx_0_1    cone_0_1_1_2_5  1
    rx_0_1    cone_0_1_1_3_0  -0.8660254037844387
    rx_0_1    cone_0_1_1_3_5  0.8660254037844385
    rx_0_1    cone_0_1_1_4_0  -1
    rx_0_1    cone_0_1_1_4_5  0.5000000000000003
    rx_0_1    cone_0_1_1_5_0  -0.8660254037844384
    rx_0_1    cone_0_1_1_6_0  -0.4999999999999998
    rx_0_1    cone_0_1_1_6_4  0.9238795325112864
    rx_0_1    cone_0_1_1_6_5  -0.5000000000000002
    rx_0_1    cone_0_1_1_7_2  0.9238795325112867
    rx_0_1    cone_0_1_1_7_3  0.793353340291236
    rx_0_1    cone_0_1_1_7_4  0.6087614290087191
    rx_0_1    cone_0_1_1_7_5  -0.8660254037844384
    rx_0_1    cone_0_1_1_8_0  0.4999999999999998
    rx_0_1    cone_0_1_1_8_1  0.793353340291236
    rx_0_1    cone_0_1_1_8_2  0.6087614290087194
    rx_0_1    cone_0_1_1_8_3  0.3826834323650912
    rx_0_1    cone_0_1_1_8_5  -1
    rx_0_1    cone_0_1_1_9_0  0.8660254037844384
    rx_0_1    cone_0_1_1_9_1  0.3826834323650911
    rx_0_1    cone_0_1_1_9_5  -0.8660254037844389
    rx_0_1    cone_0_1_1_10_0  1
    rx_0_1    cone_0_1_1_10_5  -0.5000000000000006
    rx_0_1    cone_0_1_1_11_0  0.8660254037844389
    rx_0_1    sweep_0_1_0_xp_2  -1
    rx_0_1    sweep_0_1_1_xp_0  -1
    rx_0_1    sweep_0_1_1_xp_1  -1
    rx_0_1    sweep_0_1_1_xn_0  1
    rx_0_1    sweep_0_1_1_xn_1  1
    ry_0_1    dy_def_0_0  -1
    ry_0_1    dy_def_0_1  1
    ry_0_1    cone_0_1_1_0_0  0.8660254037844387
    ry_0_1    cone_0_1_1_0_5  -0.8660254037844387
    ry_0_1    cone_0_1_1_1_0  1
    ry_0_1    cone_0_1_1_1_5  -0.5000000000000001
    ry_0_1    cone_0_1_1_2_0  0.8660254037844387
    ry_0_1    cone_0_1_1_3_0  0.4999999999999998
    ry_0_1    cone_0_1_1_3_5  0.5000000000000003
    ry_0_1    cone_0_1_1_4_5  0.8660254037844385
    ry_0_1    cone_0_1_1_5_0  -0.5000000000000004
    ry_0_1    cone_0_1_1_5_5  1
    ry_0_1    cone_0_1_1_6_0  -0.8660254037844387
    ry_0_1    cone_0_1_1_6_4  0.3826834323650906
    ry_0_1    cone_0_1_1_6_5  0.8660254037844386
    ry_0_1    cone_0_1_1_7_0  -1
    ry_0_1    cone_0_1_1_7_2  0.3826834323650897
    ry_0_1    cone_0_1_1_7_3  0.6087614290087194
    ry_0_1    cone_0_1_1_7_4  0.7933533402912364
    ry_0_1    cone_0_1_1_7_5  0.5000000000000006
    ry_0_1    cone_0_1_1_8_0  -0.8660254037844387
    ry_0_1    cone_0_1_1_8_1  0.6087614290087197
    ry_0_1    cone_0_1_1_8_2  0.7933533402912362
    ry_0_1    cone_0_1_1_8_3  0.9238795325112862
    ry_0_1    cone_0_1_1_9_0  -0.5000000000000006
    ry_0_1    cone_0_1_1_9_1  0.9238795325112862
    ry_0_1    cone_0_1_1_9_5  -0.4999999999999994
    ry_0_1    cone_0_1_1_10_5  -0.8660254037844384
    ry_0_1    cone_0_1_1_11_0  0.4999999999999994
    ry_0_1    cone_0_1_1_11_5  -1
    ry_0_1    sweep_0_1_0_yp_2  -1
    ry_0_1    sweep_0_1_1_yp_0  -1
    ry_0_1    sweep_0_1_1_yp_1  -1
    ry_0_1    sweep_0_1_1_yn_0  1
    ry_0_1    sweep_0_1_1_yn_1  1
    xi_0_1    speed_update_0_0  1
    xi_0_1    sigma_def_0_1  -4
    xi_0_1    speed_update_0_1  -1
    rx_0_2    dx_def_0_1  -1
    rx_0_2    dx_def_0_2  1
    rx_0_2    cone_0_1_2_0_0  0.4999999999999998
    rx_0_2    cone_0_1_2_0_5  0.4999999999999998
    rx_0_2    cone_0_1_2_1_5  0.8660254037844385
    rx_0_2    cone_0_1_2_2_0  -0.4999999999999999
    rx_0_2    cone_0_1_2_2_5  1
    rx_0_2    cone_0_1_2_3_0  -0.8660254037844387
    rx_0_2    cone_0_1_2_3_5  0.8660254037844385
    rx_0_2    cone_0_1_2_4_0  -1
    rx_0_2    cone_0_1_2_4_5  0.5000000000000003
    rx_0_2    cone_0_1_2_5_0  -0.8660254037844384
    rx_0_2    cone_0_1_2_6_0  -0.4999999999999998
    rx_0_2    cone_0_1_2_6_4  0.9238795325112864
    rx_0_2    cone_0_1_2_6_5  -0.5000000000000002
    rx_0_2    cone_0_1_2_7_2  0.9238795325112867
    rx_0_2    cone_0_1_2_7_3  0.793353340291236
    rx_0_2    cone_0_1_2_7_4  0.6087614290087191
    rx_0_2    cone_0_1_2_7_5  -0.8660254037844384
    rx_0_2    cone_0_1_2_8_0  0.4999999999999998
    rx_0_2    cone_0_1_2_8_1  0.793353340291236
    rx_0_2    cone_0_1_2_8_2  0.6087614290087194
    rx_0_2    cone_0_1_2_8_3  0.3826834323650912
    rx_0_2    cone_0_1_2_8_5  -1
    rx_0_2    cone_0_1_2_9_0  0.8660254037844384
    rx_0_2    cone_0_1_2_9_1  0.3826834323650911
    rx_0_2    cone_0_1_2_9_5  -0.8660254037844389
    rx_0_2    cone_0_1_2_10_0  1
    rx_0_2    cone_0_1_2_10_5  -0.5000000000000006
    rx_0_2    cone_0_1_2_11_0  0.8660254037844389
    rx_0_2    sweep_0_1_1_xp_2  -1
    rx_0_2    sweep_0_1_1_xn_2  1
    rx_0_2    sweep_0_1_2_xp_0  -1
    rx_0_2    sweep_0_1_2_xp_1  -1
    rx_0_2    sweep_0_1_2_xn_0  1
    rx_0_2    sweep_0_1_2_xn_1  1
    ry_0_2    dy_def_0_1  -1
    ry_0_2    dy_def_0_2  1
    ry_0_2    cone_0_1_2_0_0  0.8660254037844387
    ry_0_2    cone_0_1_2_0_5  -0.8660254037844387
    ry_0_2    cone_0_1_2_1_0  1
    ry_0_2    cone_0_1_2_1_5  -0.5000000000000001
    ry_0_2    cone_0_1_2_2_0  0.8660254037844387
    ry_0_2    cone_0_1_2_3_0  0.4999999999999998
    ry_0_2    cone_0_1_2_3_5  0.5000000000000003
    ry_0_2    cone_0_1_2_4_5  0.8660254037844385
    ry_0_2    cone_0_1_2_5_0  -0.5000000000000004
    ry_0_2    cone_0_1_2_5_5  1
    ry_0_2    cone_0_1_2_6_0  -0.8660254037844387
    ry_0_2    cone_0_1_2_6_4  0.3826834323650906
    ry_0_2    cone_0_1_2_6_5  0.8660254037844386
    ry_0_2    cone_0_1_2_7_0  -1
    ry_0_2    cone_0_1_2_7_2  0.3826834323650897
    ry_0_2    cone_0_1_2_7_3  0.6087614290087194
    ry_0_2    cone_0_1_2_7_4  0.7933533402912364
    ry_0_2    cone_0_1_2_7_5  0.5000000000000006
    ry_0_2    cone_0_1_2_8_0  -0.8660254037844387
    ry_0_2    cone_0_1_2_8_1  0.6087614290087197
    ry_0_2    cone_0_1_2_8_2  0.7933533402912362
    ry_0_2    cone_0_1_2_8_3  0.9238795325112862
    ry_0_2    cone_0_1_2_9_0  -0.5000000000000006
    ry_0_2    cone_0_1_2_9_1  0.9238795325112862
    ry_0_2    cone_0_1_2_9_5  -0.4999999999999994
    ry_0_2    cone_0_1_2_10_5  -0.8660254037844384
    ry_0_2    cone_0_1_2_11_0  0.4999999999999994
    ry_0_2    cone_0_1_2_11_5  -1
    ry_0_2    sweep_0_1_1_yp_2  -1
    ry_0_2    sweep_0_1_1_yn_2  1
    ry_0_2    sweep_0_1_2_yp_0  -1
    ry_0_2    sweep_0_1_2_yp_1  -1
    ry_0_2    sweep_0_1_2_yn_0  1
    ry_0_2    sweep_0_1_2_yn_1  1
    xi_0_2    speed_update_0_1  1
    xi_0_2    sigma_def_0_2  -4
    xi_0_2    speed_update_0_2  -1
    rx_0_3    dx_def_0_2  -1
    rx_0_3    dx_def_0_3  1
    rx_0_3    cone_0_1_3_0_0  0.4999999999999998
    rx_0_3    cone_0_1_3_0_5  0.4999999999999998
    rx_0_3    cone_0_1_3_1_5  0.8660254037844385
    rx_0_3    cone_0_1_3_2_0  -0.4999999999999999
    rx_0_3    cone_0_1_3_2_5  1
    rx_0_3    cone_0_1_3_3_0  -0.8660254037844387
    rx_0_3    cone_0_1_3_3_5  0.8660254037844385
    rx_0_3    cone_0_1_3_4_0  -1
    rx_0_3    cone_0_1_3_4_5  0.5000000000000003
    rx_0_3    cone_0_1_3_5_0  -0.8660254037844384
    rx_0_3    cone_0_1_3_6_0  -0.4999999999999998
    rx_0_3    cone_0_1_3_6_4  0.9238795325112864
    rx_0_3    cone_0_1_3_6_5  -0.5000000000000002
    rx_0_3    cone_0_1_3_7_2  0.9238795325112867
    rx_0_3    cone_0_1_3_7_3  0.793353340291236
    rx_0_3    cone_0_1_3_7_4  0.6087614290087191
    rx_0_3    cone_0_1_3_7_5  -0.8660254037844384
    rx_0_3    cone_0_1_3_8_0  0.4999999999999998
    rx_0_3    cone_0_1_3_8_1  0.793353340291236
    rx_0_3    cone_0_1_3_8_2  0.6087614290087194
    rx_0_3    cone_0_1_3_8_3  0.3826834323650912
    rx_0_3    cone_0_1_3_8_5  -1
    rx_0_3    cone_0_1_3_9_0  0.8660254037844384
    rx_0_3    cone_0_1_3_9_1  0.3826834323650911
    rx_0_3    cone_0_1_3_9_5  -0.8660254037844389
    rx_0_3    cone_0_1_3_10_0  1
    rx_0_3    cone_0_1_3_10_5  -0.5000000000000006
    rx_0_3    cone_0_1_3_11_0  0.8660254037844389
    rx_0_3    sweep_0_1_2_xp_2  -1
    rx_0_3    sweep_0_1_2_xn_2  1
    rx_0_3    sweep_0_1_3_xp_0  -1
    rx_0_3    sweep_0_1_3_xp_1  -1
    rx_0_3    sweep_0_1_3_xn_0  1
    rx_0_3    sweep_0_1_3_xn_1  1
    ry_0_3    dy_def_0_2  -1
    ry_0_3    dy_def_0_3  1
    ry_0_3    cone_0_1_3_0_0  0.8660254037844387
    ry_0_3    cone_0_1_3_0_5  -0.8660254037844387
    ry_0_3    cone_0_1_3_1_0  1
    ry_0_3    cone_0_1_3_1_5  -0.5000000000000001
    ry_0_3    cone_0_1_3_2_0  0.8660254037844387
    ry_0_3    cone_0_1_3_3_0  0.4999999999999998
    ry_0_3    cone_0_1_3_3_5  0.5000000000000003
    ry_0_3    cone_0_1_3_4_5  0.8660254037844385
    ry_0_3    cone_0_1_3_5_0  -0.5000000000000004
    ry_0_3    cone_0_1_3_5_5  1
    ry_0_3    cone_0_1_3_6_0  -0.8660254037844387
    ry_0_3    cone_0_1_3_6_4  0.3826834323650906
    ry_0_3    cone_0_1_3_6_5  0.8660254037844386
    ry_0_3    cone_0_1_3_7_0  -1
    ry_0_3    cone_0_1_3_7_2  0.3826834323650897
    ry_0_3    cone_0_1_3_7_3  0.6087614290087194
    ry_0_3    cone_0_1_3_7_4  0.7933533402912364
    ry_0_3    cone_0_1_3_7_5  0.5000000000000006
    ry_0_3    cone_0_1_3_8_0  -0.8660254037844387
    ry_0_3    cone_0_1_3_8_1  0.6087614290087197
    ry_0_3    cone_0_1_3_8_2  0.7933533402912362
    ry_0_3    cone_0_1_3_8_3  0.9238795325112862
    ry_0_3    cone_0_1_3_9_0  -0.5000000000000006
    ry_0_3    cone_0_1_3_9_1  0.9238795325112862
    ry_0_3    cone_0_1_3_9_5  -0.4999999999999994
    ry_0_3    cone_0_1_3_10_5  -0.8660254037844384
    ry_0_3    cone_0_1_3_11_0  0.4999999999999994
    ry_0_3    cone_0_1_3_11_5  -1
    ry_0_3    sweep_0_1_2_yp_2  -1
    ry_0_3    sweep_0_1_2_yn_2  1
    ry_0_3    sweep_0_1_3_yp_0  -1
    ry_0_3    sweep_0_1_3_yp_1  -1
    ry_0_3    sweep_0_1_3_yn_0  1
    ry_0_3    sweep_0_1_3_yn_1  1
    xi_0_3    speed_update_0_2  1
    xi_0_3    sigma_def_0_3  -4
    xi_0_3    speed_update_0_3  -1
    rx_0_4    dx_def_0_3  -1
    rx_0_4    dx_def_0_4  1
    rx_0_4    cone_0_1_4_0_0  0.4999999999999998
    rx_0_4    cone_0_1_4_0_5  0.4999999999999998
    rx_0_4    cone_0_1_4_1_5  0.8660254037844385
    rx_0_4    cone_0_1_4_2_0  -0.4999999999999999
    rx_0_4    cone_0_1_4_2_5  1
    rx_0_4    cone_0_1_4_3_0  -0.8660254037844387
    rx_0_4    cone_0_1_4_3_5  0.8660254037844385
    rx_0_4    cone_0_1_4_4_0  -1
    rx_0_4    cone_0_1_4_4_5  0.5000000000000003
    rx_0_4    cone_0_1_4_5_0  -0.8660254037844384
    rx_0_4    cone_0_1_4_6_0  -0.4999999999999998
    rx_0_4    cone_0_1_4_6_4  0.9238795325112864
    rx_0_4    cone_0_1_4_6_5  -0.5000000000000002
    rx_0_4    cone_0_1_4_7_2  0.9238795325112867
    rx_0_4    cone_0_1_4_7_3  0.793353340291236
    rx_0_4    cone_0_1_4_7_4  0.6087614290087191
    rx_0_4    cone_0_1_4_7_5  -0.8660254037844384
    rx_0_4    cone_0_1_4_8_0  0.4999999999999998
    rx_0_4    cone_0_1_4_8_1  0.793353340291236
    rx_0_4    cone_0_1_4_8_2  0.6087614290087194
    rx_0_4    cone_0_1_4_8_3  0.3826834323650912
    rx_0_4    cone_0_1_4_8_5  -1
    rx_0_4    cone_0_1_4_9_0  0.8660254037844384
    rx_0_4    cone_0_1_4_9_1  0.3826834323650911
    rx_0_4    cone_0_1_4_9_5  -0.8660254037844389
    rx_0_4    cone_0_1_4_10_0  1
    rx_0_4    cone_0_1_4_10_5  -0.5000000000000006
    rx_0_4    cone_0_1_4_11_0  0.8660254037844389
    rx_0_4    sweep_0_1_3_xp_2  -1
    rx_0_4    sweep_0_1_3_xn_2  1
    rx_0_4    sweep_0_1_4_xp_0  -1
    rx_0_4    sweep_0_1_4_xp_1  -1
    rx_0_4    sweep_0_1_4_xn_0  1
    rx_0_4    sweep_0_1_4_xn_1  1
    ry_0_4    dy_def_0_3  -1
    ry_0_4    dy_def_0_4  1
    ry_0_4    cone_0_1_4_0_0  0.8660254037844387
    ry_0_4    cone_0_1_4_0_5  -0.8660254037844387
    ry_0_4    cone_0_1_4_1_0  1
    ry_0_4    cone_0_1_4_1_5  -0.5000000000000001
    ry_0_4    cone_0_1_4_2_0  0.8660254037844387
    ry_0_4    cone_0_1_4_3_0  0.4999999999999998
    ry_0_4    cone_0_1_4_3_5  0.5000000000000003
    ry_0_4    cone_0_1_4_4_5  0.8660254037844385
    ry_0_4    cone_0_1_4_5_0  -0.5000000000000004
    ry_0_4    cone_0_1_4_5_5  1
    ry_0_4    cone_0_1_4_6_0  -0.8660254037844387
    ry_0_4    cone_0_1_4_6_4  0.3826834323650906
    ry_0_4    cone_0_1_4_6_5  0.8660254037844386
    ry_0_4    cone_0_1_4_7_0  -1
    ry_0_4    cone_0_1_4_7_2  0.3826834323650897
    ry_0_4    cone_0_1_4_7_3  0.6087614290087194
    ry_0_4    cone_0_1_4_7_4  0.7933533402912364
    ry_0_4    cone_0_1_4_7_5  0.5000000000000006
    ry_0_4    cone_0_1_4_8_0  -0.8660254037844387
    ry_0_4    cone_0_1_4_8_1  0.6087614290087197
    ry_0_4    cone_0_1_4_8_2  0.7933533402912362
    ry_0_4    cone_0_1_4_8_3  0.9238795325112862
    ry_0_4    cone_0_1_4_9_0  -0.5000000000000006
    ry_0_4    cone_0_1_4_9_1  0.9238795325112862
    ry_0_4    cone_0_1_4_9_5  -0.4999999999999994
    ry_0_4    cone_0_1_4_10_5  -0.8660254037844384
    ry_0_4    cone_0_1_4_11_0  0.4999999999999994
    ry_0_4    cone_0_1_4_11_5  -1
    ry_0_4    sweep_0_1_3_yp_2  -1
    ry_0_4    sweep_0_1_3_yn_2  1
    ry_0_4    sweep_0_1_4_yp_0  -1
    ry_0_4    sweep_0_1_4_yp_1  -1
    ry_0_4    sweep_0_1_4_yn_0  1
    ry_0_4    sweep_0_1_4_yn_1  1
    xi_0_4    speed_update_0_3  1
    xi_0_4    sigma_def_0_4  -4
    xi_0_4    speed_update_0_4  -1
    rx_0_5    dx_def_0_4  -1
    rx_0_5    dx_def_0_5  1
    rx_0_5    cone_0_1_5_0_0  0.4999999999999998
    rx_0_5    cone_0_1_5_0_5  0.4999999999999998
    rx_0_5    cone_0_1_5_1_5  0.8660254037844385
    rx_0_5    cone_0_1_5_2_0  -0.4999999999999999
    rx_0_5    cone_0_1_5_2_5  1
    rx_0_5    cone_0_1_5_3_0  -0.8660254037844387
    rx_0_5    cone_0_1_5_3_5  0.8660254037844385
    rx_0_5    cone_0_1_5_4_0  -1
    rx_0_5    cone_0_1_5_4_5  0.5000000000000003
    rx_0_5    cone_0_1_5_5_0  -0.8660254037844384
    rx_0_5    cone_0_1_5_6_0  -0.4999999999999998
    rx_0_5    cone_0_1_5_6_4  0.9238795325112864
    rx_0_5    cone_0_1_5_6_5  -0.5000000000000002
    rx_0_5    cone_0_1_5_7_2  0.9238795325112867
    rx_0_5    cone_0_1_5_7_3  0.793353340291236
    rx_0_5    cone_0_1_5_7_4  0.6087614290087191
    rx_0_5    cone_0_1_5_7_5  -0.8660254037844384
    rx_0_5    cone_0_1_5_8_0  0.4999999999999998
    rx_0_5    cone_0_1_5_8_1  0.793353340291236
    rx_0_5    cone_0_1_5_8_2  0.6087614290087194
    rx_0_5    cone_0_1_5_8_3  0.3826834323650912
    rx_0_5    cone_0_1_5_8_5  -1
    rx_0_5    cone_0_1_5_9_0  0.8660254037844384
    rx_0_5    cone_0_1_5_9_1  0.3826834323650911
    rx_0_5    cone_0_1_5_9_5  -0.8660254037844389
    rx_0_5    cone_0_1_5_10_0  1
    rx_0_5    cone_0_1_5_10_5  -0.5000000000000006
    rx_0_5    cone_0_1_5_11_0  0.8660254037844389
    rx_0_5    sweep_0_1_4_xp_2  -1
    rx_0_5    sweep_0_1_4_xn_2  1
    rx_0_5    sweep_0_1_5_xp_0  -1
    rx_0_5    sweep_0_1_5_xp_1  -1
    rx_0_5    sweep_0_1_5_xn_0  1
    rx_0_5    sweep_0_1_5_xn_1  1
    ry_0_5    dy_def_0_4  -1
    ry_0_5    dy_def_0_5  1
    ry_0_5    cone_0_1_5_0_0  0.8660254037844387
    ry_0_5    cone_0_1_5_0_5  -0.8660254037844387
    ry_0_5    cone_0_1_5_1_0  1
    ry_0_5    cone_0_1_5_1_5  -0.5000000000000001
    ry_0_5    cone_0_1_5_2_0  0.8660254037844387
    ry_0_5    cone_0_1_5_3_0  0.4999999999999998
    ry_0_5    cone_0_1_5_3_5  0.5000000000000003
    ry_0_5    cone_0_1_5_4_5  0.8660254037844385
    ry_0_5    cone_0_1_5_5_0  -0.5000000000000004
    ry_0_5    cone_0_1_5_5_5  1
    ry_0_5    cone_0_1_5_6_0  -0.8660254037844387
    ry_0_5    cone_0_1_5_6_4  0.3826834323650906
    ry_0_5    cone_0_1_5_6_5  0.8660254037844386
    ry_0_5    cone_0_1_5_7_0  -1
    ry_0_5    cone_0_1_5_7_2  0.3826834323650897
    ry_0_5    cone_0_1_5_7_3  0.6087614290087194
    ry_0_5    cone_0_1_5_7_4  0.7933533402912364
    ry_0_5    cone_0_1_5_7_5  0.5000000000000006
    ry_0_5    cone_0_1_5_8_0  -0.8660254037844387
    ry_0_5    cone_0_1_5_8_1  0.6087614290087197
    ry_0_5    cone_0_1_5_8_2  0.7933533402912362
    ry_0_5    cone_0_1_5_8_3  0.9238795325112862
    ry_0_5    cone_0_1_5_9_0  -0.5000000000000006
    ry_0_5    cone_0_1_5_9_1  0.9238795325112862
    ry_0_5    cone_0_1_5_9_5  -0.4999999999999994
    ry_0_5    cone_0_1_5_10_5  -0.8660254037844384
    ry_0_5    cone_0_1_5_11_0  0.4999999999999994
    ry_0_5    cone_0_1_5_11_5  -1
    ry_0_5    sweep_0_1_4_yp_2  -1
    ry_0_5    sweep_0_1_4_yn_2  1
    ry_0_5    sweep_0_1_5_yp_0  -1
    ry_0_5    sweep_0_1_5_yp_1  -1
    ry_0_5    sweep_0_1_5_yn_0  1
    ry_0_5    sweep_0_1_5_yn_1  1
    xi_0_5    speed_update_0_4  1
    xi_0_5    sigma_def_0_5  -4
    xi_0_5    speed_update_0_5  -1
    rx_0_6    dx_def_0_5  -1
    rx_0_6    dx_def_0_6  1
    rx_0_6    cone_0_1_6_0_0  0.4999999999999998
    rx_0_6    cone_0_1_6_0_5  0.4999999999999998
    rx_0_6    cone_0_1_6_1_5  0.8660254037844385
    rx_0_6    cone_0_1_6_2_0  -0.4999999999999999
    rx_0_6    cone_0_1_6_2_5  1
    rx_0_6    cone_0_1_6_3_0  -0.8660254037844387
    rx_0_6    cone_0_1_6_3_5  0.8660254037844385
    rx_0_6    cone_0_1_6_4_0  -1
    rx_0_6    cone_0_1_6_4_5  0.5000000000000003
    rx_0_6    cone_0_1_6_5_0  -0.8660254037844384
    rx_0_6    cone_0_1_6_6_0  -0.4999999999999998
    rx_0_6    cone_0_1_6_6_4  0.9238795325112864
    rx_0_6    cone_0_1_6_6_5  -0.5000000000000002
    rx_0_6    cone_0_1_6_7_2  0.9238795325112867
    rx_0_6    cone_0_1_6_7_3  0.793353340291236
    rx_0_6    cone_0_1_6_7_4  0.6087614290087191
    rx_0_6    cone_0_1_6_7_5  -0.8660254037844384
    rx_0_6    cone_0_1_6_8_0  0.4999999999999998
    rx_0_6    cone_0_1_6_8_1  0.793353340291236
    rx_0_6    cone_0_1_6_8_2  0.6087614290087194
    rx_0_6    cone_0_1_6_8_3  0.3826834323650912
    rx_0_6    cone_0_1_6_8_5  -1
    rx_0_6    cone_0_1_6_9_0  0.8660254037844384
    rx_0_6    cone_0_1_6_9_1  0.3826834323650911
    rx_0_6    cone_0_1_6_9_5  -0.8660254037844389
    rx_0_6    cone_0_1_6_10_0  1
    rx_0_6    cone_0_1_6_10_5  -0.5000000000000006
    rx_0_6    cone_0_1_6_11_0  0.8660254037844389
    rx_0_6    sweep_0_1_5_xp_2  -1
    rx_0_6    sweep_0_1_5_xn_2  1
    rx_0_6    sweep_0_1_6_xp_0  -1
    rx_0_6    sweep_0_1_6_xp_1  -1
    rx_0_6    sweep_0_1_6_xn_0  1
    rx_0_6    sweep_0_1_6_xn_1  1
    ry_0_6    dy_def_0_5  -1
    ry_0_6    dy_def_0_6  1
    ry_0_6    cone_0_1_6_0_0  0.8660254037844387
    ry_0_6    cone_0_1_6_0_5  -0.8660254037844387
    ry_0_6    cone_0_1_6_1_0  1
    ry_0_6    cone_0_1_6_1_5  -0.5000000000000001
    ry_0_6    cone_0_1_6_2_0  0.8660254037844387
    ry_0_6    cone_0_1_6_3_0  0.4999999999999998
    ry_0_6    cone_0_1_6_3_5  0.5000000000000003
    ry_0_6    cone_0_1_6_4_5  0.8660254037844385
    ry_0_6    cone_0_1_6_5_0  -0.5000000000000004
    ry_0_6    cone_0_1_6_5_5  1
    ry_0_6    cone_0_1_6_6_0  -0.8660254037844387
    ry_0_6    cone_0_1_6_6_4  0.3826834323650906
    ry_0_6    cone_0_1_6_6_5  0.8660254037844386
    ry_0_6    cone_0_1_6_7_0  -1
    ry_0_6    cone_0_1_6_7_2  0.3826834323650897
    ry_0_6    cone_0_1_6_7_3  0.6087614290087194
    ry_0_6    cone_0_1_6_7_4  0.7933533402912364
    ry_0_6    cone_0_1_6_7_5  0.5000000000000006
    ry_0_6    cone_0_1_6_8_0  -0.8660254037844387
    ry_0_6    cone_0_1_6_8_1  0.6087614290087197
    ry_0_6    cone_0_1_6_8_2  0.7933533402912362
    ry_0_6    cone_0_1_6_8_3  0.9238795325112862
    ry_0_6    cone_0_1_6_9_0  -0.5000000000000006
    ry_0_6    cone_0_1_6_9_1  0.9238795325112862
    ry_0_6    cone_0_1_6_9_5  -0.4999999999999994
    ry_0_6    cone_0_1_6_10_5  -0.8660254037844384
    ry_0_6    cone_0_1_6_11_0  0.4999999999999994
    ry_0_6    cone_0_1_6_11_5  -1
    ry_0_6    sweep_0_1_5_yp_2  -1
    ry_0_6    sweep_0_1_5_yn_2  1
    ry_0_6    sweep_0_1_6_yp_0  -1
    ry_0_6    sweep_0_1_6_yp_1  -1
    ry_0_6    sweep_0_1_6_yn_0  1
    ry_0_6    sweep_0_1_6_yn_1  1
    xi_0_6    speed_update_0_5  1
    xi_0_6    sigma_def_0_6  -4
    xi_0_6    speed_update_0_6  -1
    rx_0_7    dx_def_0_6  -1
    rx_0_7    dx_def_0_7  1
    rx_0_7    cone_0_1_7_0_0  0.4999999999999998
    rx_0_7    cone_0_1_7_0_5  0.4999999999999998
    rx_0_7    cone_0_1_7_1_5  0.8660254037844385
    rx_0_7    cone_0_1_7_2_0  -0.4999999999999999
    rx_0_7    cone_0_1_7_2_5  1
    rx_0_7    cone_0_1_7_3_0  -0.8660254037844387
    rx_0_7    cone_0_1_7_3_5  0.8660254037844385
    rx_0_7    cone_0_1_7_4_0  -1
    rx_0_7    cone_0_1_7_4_5  0.5000000000000003
    rx_0_7    cone_0_1_7_5_0  -0.8660254037844384
    rx_0_7    cone_0_1_7_6_0  -0.4999999999999998
    rx_0_7    cone_0_1_7_6_4  0.9238795325112864
    rx_0_7    cone_0_1_7_6_5  -0.5000000000000002
    rx_0_7    cone_0_1_7_7_2  0.9238795325112867
    rx_0_7    cone_0_1_7_7_3  0.793353340291236
    rx_0_7    cone_0_1_7_7_4  0.6087614290087191
    rx_0_7    cone_0_1_7_7_5  -0.8660254037844384
    rx_0_7    cone_0_1_7_8_0  0.4999999999999998
    rx_0_7    cone_0_1_7_8_1  0.793353340291236
    rx_0_7    cone_0_1_7_8_2  0.6087614290087194
    rx_0_7    cone_0_1_7_8_3  0.3826834323650912
    rx_0_7    cone_0_1_7_8_5  -1
    rx_0_7    cone_0_1_7_9_0  0.8660254037844384
    rx_0_7    cone_0_1_7_9_1  0.3826834323650911
    rx_0_7    cone_0_1_7_9_5  -0.8660254037844389
    rx_0_7    cone_0_1_7_10_0  1
    rx_0_7    cone_0_1_7_10_5  -0.5000000000000006
    rx_0_7    cone_0_1_7_11_0  0.8660254037844389
    rx_0_7    sweep_0_1_6_xp_2  -1
    rx_0_7    sweep_0_1_6_xn_2  1
    rx_0_7    sweep_0_1_7_xp_0  -1
    rx_0_7    sweep_0_1_7_xp_1  -1
    rx_0_7    sweep_0_1_7_xn_0  1
    rx_0_7    sweep_0_1_7_xn_1  1
    ry_0_7    dy_def_0_6  -1
    ry_0_7    dy_def_0_7  1
    ry_0_7    cone_0_1_7_0_0  0.8660254037844387
    ry_0_7    cone_0_1_7_0_5  -0.8660254037844387
    ry_0_7    cone_0_1_7_1_0  1
    ry_0_7    cone_0_1_7_1_5  -0.5000000000000001
    ry_0_7    cone_0_1_7_2_0  0.8660254037844387
    ry_0_7    cone_0_1_7_3_0  0.4999999999999998
    ry_0_7    cone_0_1_7_3_5  0.5000000000000003
    ry_0_7    cone_0_1_7_4_5  0.8660254037844385
    ry_0_7    cone_0_1_7_5_0  -0.5000000000000004
    ry_0_7    cone_0_1_7_5_5  1
    ry_0_7    cone_0_1_7_6_0  -0.8660254037844387
    ry_0_7    cone_0_1_7_6_4  0.3826834323650906
    ry_0_7    cone_0_1_7_6_5  0.8660254037844386
    ry_0_7    cone_0_1_7_7_0  -1
    ry_0_7    cone_0_1_7_7_2  0.3826834323650897
    ry_0_7    cone_0_1_7_7_3  0.6087614290087194
    ry_0_7    cone_0_1_7_7_4  0.7933533402912364
    ry_0_7    cone_0_1_7_7_5  0.5000000000000006
    ry_0_7    cone_0_1_7_8_0  -0.8660254037844387
    ry_0_7    cone_0_1_7_8_1  0.6087614290087197
    ry_0_7    cone_0_1_7_8_2  0.7933533402912362
    ry_0_7    cone_0_1_7_8_3  0.9238795325112862
    ry_0_7    cone_0_1_7_9_0  -0.5000000000000006
    ry_0_7    cone_0_1_7_9_1  0.9238795325112862
    ry_0_7    cone_0_1_7_9_5  -0.4999999999999994
    ry_0_7    cone_0_1_7_10_5  -0.8660254037844384
    ry_0_7    cone_0_1_7_11_0  0.4999999999999994
    ry_0_7    cone_0_1_7_11_5  -1
    ry_0_7    sweep_0_1_6_yp_2  -1
    ry_0_7    sweep_0_1_6_yn_2  1
    ry_0_7    sweep_0_1_7_yp_0  -1
    ry_0_7    sweep_0_1_7_yp_1  -1
    ry_0_7    sweep_0_1_7_yn_0  1
    ry_0_7    sweep_0_1_7_yn_1  1
    xi_0_7    speed_update_0_6  1
    xi_0_7    sigma_def_0_7  -4
    xi_0_7    speed_update_0_7  -1
    rx_0_8    dx_def_0_7  -1
    rx_0_8    dx_def_0_8  1
    rx_0_8    cone_0_1_8_0_0  0.4999999999999998
    rx_0_8    cone_0_1_8_0_5  0.4999999999999998
    rx_0_8    cone_0_1_8_1_5  0.8660254037844385
    rx_0_8    cone_0_1_8_2_0  -0.4999999999999999
    rx_0_8    cone_0_1_8_2_5  1
    rx_0_8    cone_0_1_8_3_0  -0.8660254037844387
    rx_0_8    cone_0_1_8_3_5  0.8660254037844385
    rx_0_8    cone_0_1_8_4_0  -1
    rx_0_8    cone_0_1_8_4_5  0.5000000000000003
    rx_0_8    cone_0_1_8_5_0  -0.8660254037844384
    rx_0_8    cone_0_1_8_6_0  -0.4999999999999998
    rx_0_8    cone_0_1_8_6_4  0.9238795325112864
    rx_0_8    cone_0_1_8_6_5  -0.5000000000000002
    rx_0_8    cone_0_1_8_7_2  0.9238795325112867
    rx_0_8    cone_0_1_8_7_3  0.793353340291236
    rx_0_8    cone_0_1_8_7_4  0.6087614290087191
    rx_0_8    cone_0_1_8_7_5  -0.8660254037844384
    rx_0_8    cone_0_1_8_8_0  0.4999999999999998
    rx_0_8    cone_0_1_8_8_1  0.793353340291236
    rx_0_8    cone_0_1_8_8_2  0.6087614290087194
    rx_0_8    cone_0_1_8_8_3  0.3826834323650912
    rx_0_8    cone_0_1_8_8_5  -1
    rx_0_8    cone_0_1_8_9_0  0.8660254037844384
    rx_0_8    cone_0_1_8_9_1  0.3826834323650911
    rx_0_8    cone_0_1_8_9_5  -0.8660254037844389
    rx_0_8    cone_0_1_8_10_0  1
    rx_0_8    cone_0_1_8_10_5  -0.5000000000000006
    rx_0_8    cone_0_1_8_11_0  0.8660254037844389
    rx_0_8    sweep_0_1_7_xp_2  -1
    rx_0_8    sweep_0_1_7_xn_2  1
    rx_0_8    sweep_0_1_8_xp_0  -1
    rx_0_8    sweep_0_1_8_xp_1  -1
    rx_0_8    sweep_0_1_8_xn_0  1
    rx_0_8    sweep_0_1_8_xn_1  1
    ry_0_8    dy_def_0_7  -1
    ry_0_8    dy_def_0_8  1
    ry_0_8    cone_0_1_8_0_0  0.8660254037844387
    ry_0_8    cone_0_1_8_0_5  -0.8660254037844387
    ry_0_8    cone_0_1_8_1_0  1
    ry_0_8    cone_0_1_8_1_5  -0.5000000000000001
    ry_0_8    cone_0_1_8_2_0  0.8660254037844387
    ry_0_8    cone_0_1_8_3_0  0.4999999999999998
    ry_0_8    cone_0_1_8_3_5  0.5000000000000003
    ry_0_8    cone_0_1_8_4_5  0.8660254037844385
    ry_0_8    cone_0_1_8_5_0  -0.5000000000000004
    ry_0_8    cone_0_1_8_5_5  1
    ry_0_8    cone_0_1_8_6_0  -0.8660254037844387
    ry_0_8    cone_0_1_8_6_4  0.3826834323650906
    ry_0_8    cone_0_1_8_6_5  0.8660254037844386
    ry_0_8    cone_0_1_8_7_0  -1
    ry_0_8    cone_0_1_8_7_2  0.3826834323650897
    ry_0_8    cone_0_1_8_7_3  0.6087614290087194
    ry_0_8    cone_0_1_8_7_4  0.7933533402912364
    ry_0_8    cone_0_1_8_7_5  0.5000000000000006
    ry_0_8    cone_0_1_8_8_0  -0.8660254037844387
    ry_0_8    cone_0_1_8_8_1  0.6087614290087197
    ry_0_8    cone_0_1_8_8_2  0.7933533402912362
    ry_0_8    cone_0_1_8_8_3  0.9238795325112862
    ry_0_8    cone_0_1_8_9_0  -0.5000000000000006
    ry_0_8    cone_0_1_8_9_1  0.9238795325112862
    ry_0_8    cone_0_1_8_9_5  -0.4999999999999994
    ry_0_8    cone_0_1_8_10_5  -0.8660254037844384
    ry_0_8    cone_0_1_8_11_0  0.4999999999999994
    ry_0_8    cone_0_1_8_11_5  -1
    ry_0_8    sweep_0_1_7_yp_2  -1
    ry_0_8    sweep_0_1_7_yn_2  1
    ry_0_8    sweep_0_1_8_yp_0  -1
    ry_0_8    sweep_0_1_8_yp_1  -1
    ry_0_8    sweep_0_1_8_yn_0  1
    ry_0_8    sweep_0_1_8_yn_1  1
    xi_0_8    speed_update_0_7  1
    xi_0_8    sigma_def_0_8  -4
    xi_0_8    speed_update_0_8  -1
    rx_0_9    dx_def_0_8  -1
    rx_0_9    dx_def_0_9  1
    rx_0_9    cone_0_1_9_0_0  0.4999999999999998
    rx_0_9    cone_0_1_9_0_5  0.4999999999999998
    rx_0_9    cone_0_1_9_1_5  0.8660254037844385
    rx_0_9    cone_0_1_9_2_0  -0.4999999999999999
    rx_0_9    cone_0_1_9_2_5  1
    rx_0_9    cone_0_1_9_3_0  -0.8660254037844387
    rx_0_9    cone_0_1_9_3_5  0.8660254037844385
    rx_0_9    cone_0_1_9_4_0  -1
    rx_0_9    cone_0_1_9_4_5  0.5000000000000003
    rx_0_9    cone_0_1_9_5_0  -0.8660254037844384
    rx_0_9    cone_0_1_9_6_0  -0.4999999999999998
    rx_0_9    cone_0_1_9_6_4  0.9238795325112864
    rx_0_9    cone_0_1_9_6_5  -0.5000000000000002
    rx_0_9    cone_0_1_9_7_2  0.9238795325112867
    rx_0_9    cone_0_1_9_7_3  0.793353340291236
    rx_0_9    cone_0_1_9_7_4  0.6087614290087191
    rx_0_9    cone_0_1_9_7_5  -0.8660254037844384
    rx_0_9    cone_0_1_9_8_0  0.4999999999999998
    rx_0_9    cone_0_1_9_8_1  0.793353340291236
    rx_0_9    cone_0_1_9_8_2  0.6087614290087194
    rx_0_9    cone_0_1_9_8_3  0.3826834323650912
    rx_0_9    cone_0_1_9_8_5  -1
    rx_0_9    cone_0_1_9_9_0  0.8660254037844384
    rx_0_9    cone_0_1_9_9_1  0.3826834323650911
    rx_0_9    cone_0_1_9_9_5  -0.8660254037844389
    rx_0_9    cone_0_1_9_10_0  1
    rx_0_9    cone_0_1_9_10_5  -0.5000000000000006
    rx_0_9    cone_0_1_9_11_0  0.8660254037844389
    rx_0_9    sweep_0_1_8_xp_2  -1
    rx_0_9    sweep_0_1_8_xn_2  1
    rx_0_9    sweep_0_1_9_xp_0  -1
    rx_0_9    sweep_0_1_9_xp_1  -1
    rx_0_9    sweep_0_1_9_xn_0  1
    rx_0_9    sweep_0_1_9_xn_1  1
    ry_0_9    dy_def_0_8  -1
    ry_0_9    dy_def_0_9  1
    ry_0_9    cone_0_1_9_0_0  0.8660254037844387
    ry_0_9    cone_0_1_9_0_5  -0.8660254037844387
    ry_0_9    cone_0_1_9_1_0  1
    ry_0_9    cone_0_1_9_1_5  -0.5000000000000001
    ry_0_9    cone_0_1_9_2_0  0.8660254037844387
    ry_0_9    cone_0_1_9_3_0  0.4999999999999998
    ry_0_9    cone_0_1_9_3_5  0.5000000000000003
    ry_0_9    cone_0_1_9_4_5  0.8660254037844385
    ry_0_9    cone_0_1_9_5_0  -0.5000000000000004
    ry_0_9    cone_0_1_9_5_5  1
    ry_0_9    cone_0_1_9_6_0  -0.8660254037844387
    ry_0_9    cone_0_1_9_6_4  0.3826834323650906
    ry_0_9    cone_0_1_9_6_5  0.8660254037844386
    ry_0_9    cone_0_1_9_7_0  -1
    ry_0_9    cone_0_1_9_7_2  0.3826834323650897
    ry_0_9    cone_0_1_9_7_3  0.6087614290087194
    ry_0_9    cone_0_1_9_7_4  0.7933533402912364
    ry_0_9    cone_0_1_9_7_5  0.5000000000000006
    ry_0_9    cone_0_1_9_8_0  -0.8660254037844387
    ry_0_9    cone_0_1_9_8_1  0.6087614290087197
    ry_0_9    cone_0_1_9_8_2  0.7933533402912362
    ry_0_9    cone_0_1_9_8_3  0.9238795325112862
    ry_0_9    cone_0_1_9_9_0  -0.5000000000000006
    ry_0_9    cone_0_1_9_9_1  0.9238795325112862
    ry_0_9    cone_0_1_9_9_5  -0.4999999999999994
    ry_0_9    cone_0_1_9_10_5  -0.8660254037844384
    ry_0_9    cone_0_1_9_11_0  0.4999999999999994
    ry_0_9    cone_0_1_9_11_5  -1
    ry_0_9    sweep_0_1_8_yp_2  -1
    ry_0_9    sweep_0_1_8_yn_2  1
    ry_0_9    sweep_0_1_9_yp_0  -1
    ry_0_9    sweep_0_1_9_yp_1  -1
    ry_0_9    sweep_0_1_9_yn_0  1
    ry_0_9    sweep_0_1_9_yn_1  1
    xi_0_9    speed_update_0_8  1
    xi_0_9    sigma_def_0_9  -4
    xi_0_9    speed_update_0_9  -1
    rx_0_10   dx_def_0_9  -1
    rx_0_10   dx_def_0_10  1
    rx_0_10   cone_0_1_10_0_0  0.4999999999999998
    rx_0_10   cone_0_1_10_0_5  0.4999999999999998
    rx_0_10   cone_0_1_10_1_5  0.8660254037844385
    rx_0_10   cone_0_1_10_2_0  -0.4999999999999999
    rx_0_10   cone_0_1_10_2_5  1
    rx_0_10   cone_0_1_10_3_0  -0.8660254037844387
    rx_0_10   cone_0_1_10_3_5  0.8660254037844385
    rx_0_10   cone_0_1_10_4_0  -1
    rx_0_10   cone_0_1_10_4_5  0.5000000000000003
    rx_0_10   cone_0_1_10_5_0  -0.8660254037844384
    rx_0_10   cone_0_1_10_6_0  -0.4999999999999998
    rx_0_10   cone_0_1_10_6_4  0.9238795325112864
    rx_0_10   cone_0_1_10_6_5  -0.5000000000000002
    rx_0_10   cone_0_1_10_7_2  0.9238795325112867
    rx_0_10   cone_0_1_10_7_3  0.793353340291236
    rx_0_10   cone_0_1_10_7_4  0.6087614290087191
    rx_0_10   cone_0_1_10_7_5  -0.8660254037844384
    rx_0_10   cone_0_1_10_8_0  0.4999999999999998
    rx_0_10   cone_0_1_10_8_1  0.793353340291236
    rx_0_10   cone_0_1_10_8_2  0.6087614290087194
    rx_0_10   cone_0_1_10_8_3  0.3826834323650912
    rx_0_10   cone_0_1_10_8_5  -1
    rx_0_10   cone_0_1_10_9_0  0.8660254037844384
    rx_0_10   cone_0_1_10_9_1  0.3826834323650911
    rx_0_10   cone_0_1_10_9_5  -0.8660254037844389
    rx_0_10   cone_0_1_10_10_0  1
    rx_0_10   cone_0_1_10_10_5  -0.5000000000000006
    rx_0_10   cone_0_1_10_11_0  0.8660254037844389
    rx_0_10   sweep_0_1_9_xp_2  -1
    rx_0_10   sweep_0_1_9_xn_2  1
    rx_0_10   sweep_0_1_10_xp_0  -1
    rx_0_10   sweep_0_1_10_xp_1  -1
    rx_0_10   sweep_0_1_10_xn_0  1
    rx_0_10   sweep_0_1_10_xn_1  1
    ry_0_10   dy_def_0_9  -1
    ry_0_10   dy_def_0_10  1
    ry_0_10   cone_0_1_10_0_0  0.8660254037844387
    ry_0_10   cone_0_1_10_0_5  -0.8660254037844387
    ry_0_10   cone_0_1_10_1_0  1
    ry_0_10   cone_0_1_10_1_5  -0.5000000000000001
    ry_0_10   cone_0_1_10_2_0  0.8660254037844387
    ry_0_10   cone_0_1_10_3_0  0.4999999999999998
    ry_0_10   cone_0_1_10_3_5  0.5000000000000003
    ry_0_10   cone_0_1_10_4_5  0.8660254037844385
    ry_0_10   cone_0_1_10_5_0  -0.5000000000000004
    ry_0_10   cone_0_1_10_5_5  1
    ry_0_10   cone_0_1_10_6_0  -0.8660254037844387
    ry_0_10   cone_0_1_10_6_4  0.3826834323650906
    ry_0_10   cone_0_1_10_6_5  0.8660254037844386
    ry_0_10   cone_0_1_10_7_0  -1
    ry_0_10   cone_0_1_10_7_2  0.3826834323650897
    ry_0_10   cone_0_1_10_7_3  0.6087614290087194
    ry_0_10   cone_0_1_10_7_4  0.7933533402912364
    ry_0_10   cone_0_1_10_7_5  0.5000000000000006
    ry_0_10   cone_0_1_10_8_0  -0.8660254037844387
    ry_0_10   cone_0_1_10_8_1  0.6087614290087197
    ry_0_10   cone_0_1_10_8_2  0.7933533402912362
    ry_0_10   cone_0_1_10_8_3  0.9238795325112862
    ry_0_10   cone_0_1_10_9_0  -0.5000000000000006
    ry_0_10   cone_0_1_10_9_1  0.9238795325112862
    ry_0_10   cone_0_1_10_9_5  -0.4999999999999994
    ry_0_10   cone_0_1_10_10_5  -0.8660254037844384
    ry_0_10   cone_0_1_10_11_0  0.4999999999999994
    ry_0_10   cone_0_1_10_11_5  -1
    ry_0_10   sweep_0_1_9_yp_2  -1
    ry_0_10   sweep_0_1_9_yn_2  1
    ry_0_10   sweep_0_1_10_yp_0  -1
    ry_0_10   sweep_0_1_10_yp_1  -1
    ry_0_10   sweep_0_1_10_yn_0  1
    ry_0_10   sweep_0_1_10_yn_1  1
    xi_0_10   speed_update_0_9  1
    xi_0_10   sigma_def_0_10  -4
    xi_0_10   speed_update_0_10  -1
    rx_0_11   dx_def_0_10  -1
    rx_0_11   dx_def_0_11  1
    rx_0_11   cone_0_1_11_0_0  0.4999999999999998
    rx_0_11   cone_0_1_11_0_5  0.4999999999999998
    rx_0_11   cone_0_1_11_1_5  0.8660254037844385
    rx_0_11   cone_0_1_11_2_0  -0.4999999999999999
    rx_0_11   cone_0_1_11_2_5  1
    rx_0_11   cone_0_1_11_3_0  -0.8660254037844387
    rx_0_11   cone_0_1_11_3_5  0.8660254037844385
    rx_0_11   cone_0_1_11_4_0  -1
    rx_0_11   cone_0_1_11_4_5  0.5000000000000003
    rx_0_11   cone_0_1_11_5_0  -0.8660254037844384
    rx_0_11   cone_0_1_11_6_0  -0.4999999999999998
    rx_0_11   cone_0_1_11_6_4  0.9238795325112864
    rx_0_11   cone_0_1_11_6_5  -0.5000000000000002
    rx_0_11   cone_0_1_11_7_2  0.9238795325112867
    rx_0_11   cone_0_1_11_7_3  0.793353340291236
    rx_0_11   cone_0_1_11_7_4  0.6087614290087191
    rx_0_11   cone_0_1_11_7_5  -0.8660254037844384
    rx_0_11   cone_0_1_11_8_0  0.4999999999999998
    rx_0_11   cone_0_1_11_8_1  0.793353340291236
    rx_0_11   cone_0_1_11_8_2  0.6087614290087194
    rx_0_11   cone_0_1_11_8_3  0.3826834323650912
    rx_0_11   cone_0_1_11_8_5  -1
    rx_0_11   cone_0_1_11_9_0  0.8660254037844384
    rx_0_11   cone_0_1_11_9_1  0.3826834323650911
    rx_0_11   cone_0_1_11_9_5  -0.8660254037844389
    rx_0_11   cone_0_1_11_10_0  1
    rx_0_11   cone_0_1_11_10_5  -0.5000000000000006
    rx_0_11   cone_0_1_11_11_0  0.8660254037844389
    rx_0_11   sweep_0_1_10_xp_2  -1
    rx_0_11   sweep_0_1_10_xn_2  1
    rx_0_11   sweep_0_1_11_xp_0  -1
    rx_0_11   sweep_0_1_11_xp_1  -1
    rx_0_11   sweep_0_1_11_xn_0  1
    rx_0_11   sweep_0_1_11_xn_1  1
    ry_0_11   dy_def_0_10  -1
    ry_0_11   dy_def_0_11  1
    ry_0_11   cone_0_1_11_0_0  0.8660254037844387
    ry_0_11   cone_0_1_11_0_5  -0.8660254037844387
    ry_0_11   cone_0_1_11_1_0  1
    ry_0_11   cone_0_1_11_1_5  -0.5000000000000001
    ry_0_11   cone_0_1_11_2_0  0.8660254037844387
    ry_0_11   cone_0_1_11_3_0  0.4999999999999998
    ry_0_11   cone_0_1_11_3_5  0.5000000000000003
    ry_0_11   cone_0_1_11_4_5  0.8660254037844385
    ry_0_11   cone_0_1_11_5_0  -0.5000000000000004
    ry_0_11   cone_0_1_11_5_5  1
    ry_0_11   cone_0_1_11_6_0  -0.8660254037844387
    ry_0_11   cone_0_1_11_6_4  0.3826834323650906
    ry_0_11   cone_0_1_11_6_5  0.8660254037844386
    ry_0_11   cone_0_1_11_7_0  -1
    ry_0_11   cone_0_1_11_7_2  0.3826834323650897
    ry_0_11   cone_0_1_11_7_3  0.6087614290087194
    ry_0_11   cone_0_1_11_7_4  0.7933533402912364
    ry_0_11   cone_0_1_11_7_5  0.5000000000000006
    ry_0_11   cone_0_1_11_8_0  -0.8660254037844387
    ry_0_11   cone_0_1_11_8_1  0.6087614290087197
    ry_0_11   cone_0_1_11_8_2  0.7933533402912362
    ry_0_11   cone_0_1_11_8_3  0.9238795325112862
    ry_0_11   cone_0_1_11_9_0  -0.5000000000000006
    ry_0_11   cone_0_1_11_9_1  0.9238795325112862
    ry_0_11   cone_0_1_11_9_5  -0.4999999999999994
    ry_0_11   cone_0_1_11_10_5  -0.8660254037844384
    ry_0_11   cone_0_1_11_11_0  0.4999999999999994
    ry_0_11   cone_0_1_11_11_5  -1
    ry_0_11   sweep_0_1_10_yp_2  -1
    ry_0_11   sweep_0_1_10_yn_2  1
    ry_0_11   sweep_0_1_11_yp_0  -1
    ry_0_11   sweep_0_1_11_yp_1  -1
    ry_0_11   sweep_0_1_11_yn_0  1
    ry_0_11   sweep_0_1_11_yn_1  1
    xi_0_11   speed_update_0_10  1
    xi_0_11   sigma_def_0_11  -4
    xi_0_11   speed_update_0_11  -1
    rx_0_12   dx_def_0_11  -1
    rx_0_12   cone_0_1_12_0_0  0.4999999999999998
    rx_0_12   cone_0_1_12_0_5  0.4999999999999998
    rx_0_12   cone_0_1_12_1_5  0.8660254037844385
    rx_0_12   cone_0_1_12_2_0  -0.4999999999999999
    rx_0_12   cone_0_1_12_2_5  1
    rx_0_12   cone_0_1_12_3_0  -0.8660254037844387
    rx_0_12   cone_0_1_12_3_5  0.8660254037844385
    rx_0_12   cone_0_1_12_4_0  -1
    rx_0_12   cone_0_1_12_4_5  0.5000000000000003
    rx_0_12   cone_0_1_12_5_0  -0.8660254037844384
    rx_0_12   cone_0_1_12_6_0  -0.4999999999999998
    rx_0_12   cone_0_1_12_6_4  0.9238795325112864
    rx_0_12   cone_0_1_12_6_5  -0.5000000000000002
    rx_0_12   cone_0_1_12_7_2  0.9238795325112867
    rx_0_12   cone_0_1_12_7_3  0.793353340291236
    rx_0_12   cone_0_1_12_7_4  0.6087614290087191
    rx_0_12   cone_0_1_12_7_5  -0.8660254037844384
    rx_0_12   cone_0_1_12_8_0  0.4999999999999998
    rx_0_12   cone_0_1_12_8_1  0.793353340291236
    rx_0_12   cone_0_1_12_8_2  0.6087614290087194
    rx_0_12   cone_0_1_12_8_3  0.3826834323650912
    rx_0_12   cone_0_1_12_8_5  -1
    rx_0_12   cone_0_1_12_9_0  0.8660254037844384
    rx_0_12   cone_0_1_12_9_1  0.3826834323650911
    rx_0_12   cone_0_1_12_9_5  -0.8660254037844389
    rx_0_12   cone_0_1_12_10_0  1
    rx_0_12   cone_0_1_12_10_5  -0.5000000000000006
    rx_0_12   cone_0_1_12_11_0  0.8660254037844389
    rx_0_12   sweep_0_1_11_xp_2  -1
    rx_0_12   sweep_0_1_11_xn_2  1
    ry_0_12   dy_def_0_11  -1
    ry_0_12   cone_0_1_12_0_0  0.8660254037844387
    ry_0_12   cone_0_1_12_0_5  -0.8660254037844387
    ry_0_12   cone_0_1_12_1_0  1
    ry_0_12   cone_0_1_12_1_5  -0.5000000000000001
    ry_0_12   cone_0_1_12_2_0  0.8660254037844387
    ry_0_12   cone_0_1_12_3_0  0.4999999999999998
    ry_0_12   cone_0_1_12_3_5  0.5000000000000003
    ry_0_12   cone_0_1_12_4_5  0.8660254037844385
    ry_0_12   cone_0_1_12_5_0  -0.5000000000000004
    ry_0_12   cone_0_1_12_5_5  1
    ry_0_12   cone_0_1_12_6_0  -0.8660254037844387
    ry_0_12   cone_0_1_12_6_4  0.3826834323650906
    ry_0_12   cone_0_1_12_6_5  0.8660254037844386
    ry_0_12   cone_0_1_12_7_0  -1
    ry_0_12   cone_0_1_12_7_2  0.3826834323650897
    ry_0_12   cone_0_1_12_7_3  0.6087614290087194
    ry_0_12   cone_0_1_12_7_4  0.7933533402912364
    ry_0_12   cone_0_1_12_7_5  0.5000000000000006
    ry_0_12   cone_0_1_12_8_0  -0.8660254037844387
    ry_0_12   cone_0_1_12_8_1  0.6087614290087197
    ry_0_12   cone_0_1_12_8_2  0.7933533402912362
    ry_0_12   cone_0_1_12_8_3  0.9238795325112862
    ry_0_12   cone_0_1_12_9_0  -0.5000000000000006
    ry_0_12   cone_0_1_12_9_1  0.9238795325112862
    ry_0_12   cone_0_1_12_9_5  -0.4999999999999994
    ry_0_12   cone_0_1_12_10_5  -0.8660254037844384
    ry_0_12   cone_0_1_12_11_0  0.4999999999999994
    ry_0_12   cone_0_1_12_11_5  -1
    ry_0_12   sweep_0_1_11_yp_2  -1
    ry_0_12   sweep_0_1_11_yn_2  1
    xi_0_12   speed_update_0_11  1
    MARKER0000  'MARKER'  'INTORG'
    bori_0_0_0  ori_onehot_0_0  1
    bori_0_0_1  ori_onehot_0_0  1
    bori_0_0_2  ori_onehot_0_0  1
    bori_0_0_3  ori_onehot_0_0  1
    bori_0_0_4  ori_onehot_0_0  1
    bori_0_0_5  ori_onehot_0_0  1
    bori_0_0_6  ori_onehot_0_0  1
    bori_0_0_7  ori_onehot_0_0  1
    bori_0_0_8  ori_onehot_0_0  1
    bori_0_0_8  flow_out_0_0_8  -1
    bori_0_0_9  ori_onehot_0_0  1
    bori_0_0_10  ori_onehot_0_0  1
    bori_0_0_11  ori_onehot_0_0  1
    bori_0_1_0  ori_onehot_0_1  1
    bori_0_1_0  flow_in_0_0_0  -1
    bori_0_1_0  flow_out_0_1_0  -1
    bori_0_1_0  cone_0_1_1_0_0  2.962436070859128
    bori_0_1_0  cone_0_1_1_0_5  1.8539235540150463
    bori_0_1_1  ori_onehot_0_1  1
    bori_0_1_1  flow_in_0_0_1  -1
    bori_0_1_1  flow_out_0_1_1  -1
    bori_0_1_1  cone_0_1_1_1_0  2.1910000000000003
    bori_0_1_1  cone_0_1_1_1_5  2.3590386112375716
    bori_0_1_2  ori_onehot_0_1  1
    bori_0_1_2  flow_in_0_0_2  -1
    bori_0_1_2  flow_out_0_1_2  -1
    bori_0_1_2  cone_0_1_1_2_0  2.722436070859129
    bori_0_1_2  cone_0_1_1_2_5  2.291
    bori_0_1_3  ori_onehot_0_1  1
    bori_0_1_3  flow_in_0_0_3  -1
    bori_0_1_3  flow_out_0_1_3  -1
    bori_0_1_3  cone_0_1_1_3_0  2.5833464174210414
    bori_0_1_3  cone_0_1_1_3_5  2.999038611237573
    bori_0_1_4  ori_onehot_0_1  1
    bori_0_1_4  flow_in_0_0_4  -1
    bori_0_1_4  flow_out_0_1_4  -1
    bori_0_1_4  cone_0_1_1_4_0  1.8109999999999997
    bori_0_1_4  cone_0_1_1_4_5  2.9624360708591295
    bori_0_1_5  ori_onehot_0_1  1
    bori_0_1_5  flow_in_0_0_5  -1
    bori_0_1_5  flow_out_0_1_5  -1
    bori_0_1_5  cone_0_1_1_5_0  1.9433464174210413
    bori_0_1_5  cone_0_1_1_5_5  2.1910000000000003
    bori_0_1_6  ori_onehot_0_1  1
    bori_0_1_6  flow_in_0_0_6  -1
    bori_0_1_6  flow_out_0_1_6  -1
    bori_0_1_6  cone_0_1_1_6_0  1.613923554015046
    bori_0_1_6  cone_0_1_1_6_4  0.11157794517579989
    bori_0_1_6  cone_0_1_1_6_5  2.722436070859129
    bori_0_1_7  ori_onehot_0_1  1
    bori_0_1_7  flow_in_0_0_7  -1
    bori_0_1_7  flow_out_0_1_7  -1
    bori_0_1_7  cone_0_1_1_7_0  0.9109999999999998
    bori_0_1_7  cone_0_1_1_7_2  0.11157794517579811
    bori_0_1_7  cone_0_1_1_7_3  0.28685793247266744
    bori_0_1_7  cone_0_1_1_7_4  0.2683987413444151
    bori_0_1_7  cone_0_1_1_7_5  2.5833464174210423
    bori_0_1_8  ori_onehot_0_1  1
    bori_0_1_8  flow_in_0_0_8  -1
    bori_0_1_8  flow_out_0_1_8  -1
    bori_0_1_8  cone_0_1_1_8_0  1.8539235540150463
    bori_0_1_8  cone_0_1_1_8_1  0.286857932472667
    bori_0_1_8  cone_0_1_1_8_2  0.26839874134441466
    bori_0_1_8  cone_0_1_1_8_3  0.05745833516118015
    bori_0_1_8  cone_0_1_1_8_5  1.8109999999999997
    bori_0_1_9  ori_onehot_0_1  1
    bori_0_1_9  flow_in_0_0_9  -1
    bori_0_1_9  flow_out_0_1_9  -1
    bori_0_1_9  cone_0_1_1_9_0  2.3590386112375725
    bori_0_1_9  cone_0_1_1_9_1  0.05745833516118015
    bori_0_1_9  cone_0_1_1_9_5  1.9433464174210417
    bori_0_1_10  ori_onehot_0_1  1
    bori_0_1_10  flow_in_0_0_10  -1
    bori_0_1_10  flow_out_0_1_10  -1
    bori_0_1_10  cone_0_1_1_10_0  2.2910000000000004
    bori_0_1_10  cone_0_1_1_10_5  1.6139235540150476
    bori_0_1_11  ori_onehot_0_1  1
    bori_0_1_11  flow_in_0_0_11  -1
    bori_0_1_11  flow_out_0_1_11  -1
    bori_0_1_11  cone_0_1_1_11_0  2.999038611237572
    bori_0_1_11  cone_0_1_1_11_5  0.9109999999999998
    bori_0_2_0  ori_onehot_0_2  1
    bori_0_2_0  flow_in_0_1_0  -1
    bori_0_2_0  flow_out_0_2_0  -1
    bori_0_2_0  cone_0_1_2_0_0  2.962436070859128
    bori_0_2_0  cone_0_1_2_0_5  1.8539235540150463
    bori_0_2_1  ori_onehot_0_2  1
    bori_0_2_1  flow_in_0_1_1  -1
    bori_0_2_1  flow_out_0_2_1  -1
    bori_0_2_1  cone_0_1_2_1_0  2.1910000000000003
    bori_0_2_1  cone_0_1_2_1_5  2.3590386112375716
    bori_0_2_2  ori_onehot_0_2  1
    bori_0_2_2  flow_in_0_1_2  -1
    bori_0_2_2  flow_out_0_2_2  -1
    bori_0_2_2  cone_0_1_2_2_0  2.722436070859129
    bori_0_2_2  cone_0_1_2_2_5  2.291
    bori_0_2_3  ori_onehot_0_2  1
    bori_0_2_3  flow_in_0_1_3  -1
    bori_0_2_3  flow_out_0_2_3  -1
    bori_0_2_3  cone_0_1_2_3_0  2.5833464174210414
    bori_0_2_3  cone_0_1_2_3_5  2.999038611237573
    bori_0_2_4  ori_onehot_0_2  1
    bori_0_2_4  flow_in_0_1_4  -1
    bori_0_2_4  flow_out_0_2_4  -1
    bori_0_2_4  cone_0_1_2_4_0  1.8109999999999997
    bori_0_2_4  cone_0_1_2_4_5  2.9624360708591295
    bori_0_2_5  ori_onehot_0_2  1
    bori_0_2_5  flow_in_0_1_5  -1
    bori_0_2_5  flow_out_0_2_5  -1
    bori_0_2_5  cone_0_1_2_5_0  1.9433464174210413
    bori_0_2_5  cone_0_1_2_5_5  2.1910000000000003
    bori_0_2_6  ori_onehot_0_2  1
    bori_0_2_6  flow_in_0_1_6  -1
    bori_0_2_6  flow_out_0_2_6  -1
    bori_0_2_6  cone_0_1_2_6_0  1.613923554015046
    bori_0_2_6  cone_0_1_2_6_4  0.11157794517579989
    bori_0_2_6  cone_0_1_2_6_5  2.722436070859129
    bori_0_2_7  ori_onehot_0_2  1
    bori_0_2_7  flow_in_0_1_7  -1
    bori_0_2_7  flow_out_0_2_7  -1
    bori_0_2_7  cone_0_1_2_7_0  0.9109999999999998
    bori_0_2_7  cone_0_1_2_7_2  0.11157794517579811
    bori_0_2_7  cone_0_1_2_7_3  0.28685793247266744
    bori_0_2_7  cone_0_1_2_7_4  0.2683987413444151
    bori_0_2_7  cone_0_1_2_7_5  2.5833464174210423
    bori_0_2_8  ori_onehot_0_2  1
    bori_0_2_8  flow_in_0_1_8  -1
    bori_0_2_8  flow_out_0_2_8  -1
    bori_0_2_8  cone_0_1_2_8_0  1.8539235540150463
    bori_0_2_8  cone_0_1_2_8_1  0.286857932472667
    bori_0_2_8  cone_0_1_2_8_2  0.26839874134441466
    bori_0_2_8  cone_0_1_2_8_3  0.05745833516118015
    bori_0_2_8  cone_0_1_2_8_5  1.8109999999999997
    bori_0_2_9  ori_onehot_0_2  1
    bori_0_2_9  flow_in_0_1_9  -1
    bori_0_2_9  flow_out_0_2_9  -1
    bori_0_2_9  cone_0_1_2_9_0  2.3590386112375725
    bori_0_2_9  cone_0_1_2_9_1  0.05745833516118015
    bori_0_2_9  cone_0_1_2_9_5  1.9433464174210417
    bori_0_2_10  ori_onehot_0_2  1
    bori_0_2_10  flow_in_0_1_10  -1
    bori_0_2_10  flow_out_0_2_10  -1
    bori_0_2_10  cone_0_1_2_10_0  2.2910000000000004
    bori_0_2_10  cone_0_1_2_10_5  1.6139235540150476
    bori_0_2_11  ori_onehot_0_2  1
    bori_0_2_11  flow_in_0_1_11  -1
    bori_0_2_11  flow_out_0_2_11  -1
    bori_0_2_11  cone_0_1_2_11_0  2.999038611237572
    bori_0_2_11  cone_0_1_2_11_5  0.9109999999999998
    bori_0_3_0  ori_onehot_0_3  1
    bori_0_3_0  flow_in_0_2_0  -1
    bori_0_3_0  flow_out_0_3_0  -1
    bori_0_3_0  cone_0_1_3_0_0  2.962436070859128
    bori_0_3_0  cone_0_1_3_0_5  1.8539235540150463
    bori_0_3_1  ori_onehot_0_3  1
    bori_0_3_1  flow_in_0_2_1  -1
    bori_0_3_1  flow_out_0_3_1  -1
    bori_0_3_1  cone_0_1_3_1_0  2.1910000000000003
    bori_0_3_1  cone_0_1_3_1_5  2.3590386112375716
    bori_0_3_2  ori_onehot_0_3  1
    bori_0_3_2  flow_in_0_2_2  -1
    bori_0_3_2  flow_out_0_3_2  -1
    bori_0_3_2  cone_0_1_3_2_0  2.722436070859129
    bori_0_3_2  cone_0_1_3_2_5  2.291
    bori_0_3_3  ori_onehot_0_3  1
    bori_0_3_3  flow_in_0_2_3  -1
    bori_0_3_3  flow_out_0_3_3  -1
    bori_0_3_3  cone_0_1_3_3_0  2.5833464174210414
    bori_0_3_3  cone_0_1_3_3_5  2.999038611237573
    bori_0_3_4  ori_onehot_0_3  1
    bori_0_3_4  flow_in_0_2_4  -1
    bori_0_3_4  flow_out_0_3_4  -1
    bori_0_3_4  cone_0_1_3_4_0  1.8109999999999997
    bori_0_3_4  cone_0_1_3_4_5  2.9624360708591295
    bori_0_3_5  ori_onehot_0_3  1
    bori_0_3_5  flow_in_0_2_5  -1
    bori_0_3_5  flow_out_0_3_5  -1
    bori_0_3_5  cone_0_1_3_5_0  1.9433464174210413
    bori_0_3_5  cone_0_1_3_5_5  2.1910000000000003
    bori_0_3_6  ori_onehot_0_3  1
    bori_0_3_6  flow_in_0_2_6  -1
    bori_0_3_6  flow_out_0_3_6  -1
    bori_0_3_6  cone_0_1_3_6_0  1.613923554015046
    bori_0_3_6  cone_0_1_3_6_4  0.11157794517579989
    bori_0_3_6  cone_0_1_3_6_5  2.722436070859129
    bori_0_3_7  ori_onehot_0_3  1
    bori_0_3_7  flow_in_0_2_7  -1
    bori_0_3_7  flow_out_0_3_7  -1
    bori_0_3_7  cone_0_1_3_7_0  0.9109999999999998
    bori_0_3_7  cone_0_1_3_7_2  0.11157794517579811
    bori_0_3_7  cone_0_1_3_7_3  0.28685793247266744
    bori_0_3_7  cone_0_1_3_7_4  0.2683987413444151
    bori_0_3_7  cone_0_1_3_7_5  2.5833464174210423
    bori_0_3_8  ori_onehot_0_3  1
    bori_0_3_8  flow_in_0_2_8  -1
    bori_0_3_8  flow_out_0_3_8  -1
    bori_0_3_8  cone_0_1_3_8_0  1.8539235540150463
    bori_0_3_8  cone_0_1_3_8_1  0.286857932472667
    bori_0_3_8  cone_0_1_3_8_2  0.26839874134441466
    bori_0_3_8  cone_0_1_3_8_3  0.05745833516118015
    bori_0_3_8  cone_0_1_3_8_5  1.8109999999999997
    bori_0_3_9  ori_onehot_0_3  1
    bori_0_3_9  flow_in_0_2_9  -1
    bori_0_3_9  flow_out_0_3_9  -1
    bori_0_3_9  cone_0_1_3_9_0  2.3590386112375725
    bori_0_3_9  cone_0_1_3_9_1  0.05745833516118015
    bori_0_3_9  cone_0_1_3_9_5  1.9433464174210417
    bori_0_3_10  ori_onehot_0_3  1
    bori_0_3_10  flow_in_0_2_10  -1
    bori_0_3_10  flow_out_0_3_10  -1
    bori_0_3_10  cone_0_1_3_10_0  2.2910000000000004
    bori_0_3_10  cone_0_1_3_10_5  1.6139235540150476
    bori_0_3_11  ori_onehot_0_3  1
    bori_0_3_11  flow_in_0_2_11  -1
    bori_0_3_11  flow_out_0_3_11  -1
    bori_0_3_11  cone_0_1_3_11_0  2.999038611237572
    bori_0_3_11  cone_0_1_3_11_5  0.9109999999999998
    bori_0_4_0  ori_onehot_0_4  1
    bori_0_4_0  flow_in_0_3_0  -1
    bori_0_4_0  flow_out_0_4_0  -1
    bori_0_4_0  cone_0_1_4_0_0  2.962436070859128
    bori_0_4_0  cone_0_1_4_0_5  1.8539235540150463
    bori_0_4_1  ori_onehot_0_4  1
    bori_0_4_1  flow_in_0_3_1  -1
    bori_0_4_1  flow_out_0_4_1  -1
    bori_0_4_1  cone_0_1_4_1_0  2.1910000000000003
    bori_0_4_1  cone_0_1_4_1_5  2.3590386112375716
    bori_0_4_2  ori_onehot_0_4  1
    bori_0_4_2  flow_in_0_3_2  -1
    bori_0_4_2  flow_out_0_4_2  -1
    bori_0_4_2  cone_0_1_4_2_0  2.722436070859129
    bori_0_4_2  cone_0_1_4_2_5  2.291
    bori_0_4_3  ori_onehot_0_4  1
    bori_0_4_3  flow_in_0_3_3  -1
    bori_0_4_3  flow_out_0_4_3  -1
    bori_0_4_3  cone_0_1_4_3_0  2.5833464174210414
    bori_0_4_3  cone_0_1_4_3_5  2.999038611237573
    bori_0_4_4  ori_onehot_0_4  1
    bori_0_4_4  flow_in_0_3_4  -1
    bori_0_4_4  flow_out_0_4_4  -1
    bori_0_4_4  cone_0_1_4_4_0  1.8109999999999997
    bori_0_4_4  cone_0_1_4_4_5  2.9624360708591295
    bori_0_4_5  ori_onehot_0_4  1
    bori_0_4_5  flow_in_0_3_5  -1
    bori_0_4_5  flow_out_0_4_5  -1
    bori_0_4_5  cone_0_1_4_5_0  1.9433464174210413
    bori_0_4_5  cone_0_1_4_5_5  2.1910000000000003
    bori_0_4_6  ori_onehot_0_4  1
    bori_0_4_6  flow_in_0_3_6  -1
    bori_0_4_6  flow_out_0_4_6  -1
    bori_0_4_6  cone_0_1_4_6_0  1.613923554015046
    bori_0_4_6  cone_0_1_4_6_4  0.11157794517579989
    bori_0_4_6  cone_0_1_4_6_5  2.722436070859129
    bori_0_4_7  ori_onehot_0_4  1
    bori_0_4_7  flow_in_0_3_7  -1
    bori_0_4_7  flow_out_0_4_7  -1
    bori_0_4_7  cone_0_1_4_7_0  0.9109999999999998
    bori_0_4_7  cone_0_1_4_7_2  0.11157794517579811
    bori_0_4_7  cone_0_1_4_7_3  0.28685793247266744
    bori_0_4_7  cone_0_1_4_7_4  0.2683987413444151
    bori_0_4_7  cone_0_1_4_7_5  2.5833464174210423
    bori_0_4_8  ori_onehot_0_4  1
    bori_0_4_8  flow_in_0_3_8  -1
    bori_0_4_8  flow_out_0_4_8  -1
    bori_0_4_8  cone_0_1_4_8_0  1.8539235540150463
    bori_0_4_8  cone_0_1_4_8_1  0.286857932472667
    bori_0_4_8  cone_0_1_4_8_2  0.26839874134441466
    bori_0_4_8  cone_0_1_4_8_3  0.05745833516118015
    bori_0_4_8  cone_0_1_4_8_5  1.8109999999999997
    bori_0_4_9  ori_onehot_0_4  1
    bori_0_4_9  flow_in_0_3_9  -1
    bori_0_4_9  flow_out_0_4_9  -1
    bori_0_4_9  cone_0_1_4_9_0  2.3590386112375725
    bori_0_4_9  cone_0_1_4_9_1  0.05745833516118015
    bori_0_4_9  cone_0_1_4_9_5  1.9433464174210417
    bori_0_4_10  ori_onehot_0_4  1
    bori_0_4_10  flow_in_0_3_10  -1
    bori_0_4_10  flow_out_0_4_10  -1
    bori_0_4_10  cone_0_1_4_10_0  2.2910000000000004
    bori_0_4_10  cone_0_1_4_10_5  1.6139235540150476
    bori_0_4_11  ori_onehot_0_4  1
    bori_0_4_11  flow_in_0_3_11  -1
    bori_0_4_11  flow_out_0_4_11  -1
    bori_0_4_11  cone_0_1_4_11_0  2.999038611237572
    bori_0_4_11  cone_0_1_4_11_5  0.9109999999999998
    bori_0_5_0  ori_onehot_0_5  1
    bori_0_5_0  flow_in_0_4_0  -1
    bori_0_5_0  flow_out_0_5_0  -1
    bori_0_5_0  cone_0_1_5_0_0  2.962436070859128
    bori_0_5_0  cone_0_1_5_0_5  1.8539235540150463
    bori_0_5_1  ori_onehot_0_5  1
    bori_0_5_1  flow_in_0_4_1  -1
    bori_0_5_1  flow_out_0_5_1  -1
    bori_0_5_1  cone_0_1_5_1_0  2.1910000000000003
    bori_0_5_1  cone_0_1_5_1_5  2.3590386112375716
    bori_0_5_2  ori_onehot_0_5  1
    bori_0_5_2  flow_in_0_4_2  -1
    bori_0_5_2  flow_out_0_5_2  -1
    bori_0_5_2  cone_0_1_5_2_0  2.722436070859129
    bori_0_5_2  cone_0_1_5_2_5  2.291
    bori_0_5_3  ori_onehot_0_5  1
    bori_0_5_3  flow_in_0_4_3  -1
    bori_0_5_3  flow_out_0_5_3  -1
    bori_0_5_3  cone_0_1_5_3_0  2.5833464174210414
    bori_0_5_3  cone_0_1_5_3_5  2.999038611237573
    bori_0_5_4  ori_onehot_0_5  1
    bori_0_5_4  flow_in_0_4_4  -1
    bori_0_5_4  flow_out_0_5_4  -1
    bori_0_5_4  cone_0_1_5_4_0  1.8109999999999997
    bori_0_5_4  cone_0_1_5_4_5  2.9624360708591295
    bori_0_5_5  ori_onehot_0_5  1
    bori_0_5_5  flow_in_0_4_5  -1
    bori_0_5_5  flow_out_0_5_5  -1
    bori_0_5_5  cone_0_1_5_5_0  1.9433464174210413
    bori_0_5_5  cone_0_1_5_5_5  2.1910000000000003
    bori_0_5_6  ori_onehot_0_5  1
    bori_0_5_6  flow_in_0_4_6  -1
    bori_0_5_6  flow_out_0_5_6  -1
    bori_0_5_6  cone_0_1_5_6_0  1.613923554015046
    bori_0_5_6  cone_0_1_5_6_4  0.11157794517579989
    bori_0_5_6  cone_0_1_5_6_5  2.722436070859129
    bori_0_5_7  ori_onehot_0_5  1
    bori_0_5_7  flow_in_0_4_7  -1
    bori_0_5_7  flow_out_0_5_7  -1
    bori_0_5_7  cone_0_1_5_7_0  0.9109999999999998
    bori_0_5_7  cone_0_1_5_7_2  0.11157794517579811
    bori_0_5_7  cone_0_1_5_7_3  0.28685793247266744
    bori_0_5_7  cone_0_1_5_7_4  0.2683987413444151
    bori_0_5_7  cone_0_1_5_7_5  2.5833464174210423
    bori_0_5_8  ori_onehot_0_5  1
    bori_0_5_8  flow_in_0_4_8  -1
    bori_0_5_8  flow_out_0_5_8  -1
    bori_0_5_8  cone_0_1_5_8_0  1.8539235540150463
    bori_0_5_8  cone_0_1_5_8_1  0.286857932472667
    bori_0_5_8  cone_0_1_5_8_2  0.26839874134441466
    bori_0_5_8  cone_0_1_5_8_3  0.05745833516118015
    bori_0_5_8  cone_0_1_5_8_5  1.8109999999999997
    bori_0_5_9  ori_onehot_0_5  1
    bori_0_5_9  flow_in_0_4_9  -1
    bori_0_5_9  flow_out_0_5_9  -1
    bori_0_5_9  cone_0_1_5_9_0  2.3590386112375725
    bori_0_5_9  cone_0_1_5_9_1  0.05745833516118015
    bori_0_5_9  cone_0_1_5_9_5  1.9433464174210417
    bori_0_5_10  ori_onehot_0_5  1
    bori_0_5_10  flow_in_0_4_10  -1
    bori_0_5_10  flow_out_0_5_10  -1
    bori_0_5_10  cone_0_1_5_10_0  2.2910000000000004
    bori_0_5_10  cone_0_1_5_10_5  1.6139235540150476
    bori_0_5_11  ori_onehot_0_5  1
    bori_0_5_11  flow_in_0_4_11  -1
    bori_0_5_11  flow_out_0_5_11  -1
    bori_0_5_11  cone_0_1_5_11_0  2.999038611237572
    bori_0_5_11  cone_0_1_5_11_5  0.9109999999999998
    bori_0_6_0  ori_onehot_0_6  1
    bori_0_6_0  flow_in_0_5_0  -1
    bori_0_6_0  flow_out_0_6_0  -1
    bori_0_6_0  cone_0_1_6_0_0  2.962436070859128
    bori_0_6_0  cone_0_1_6_0_5  1.8539235540150463
    bori_0_6_1  ori_onehot_0_6  1
    bori_0_6_1  flow_in_0_5_1  -1
    bori_0_6_1  flow_out_0_6_1  -1
    bori_0_6_1  cone_0_1_6_1_0  2.1910000000000003
    bori_0_6_1  cone_0_1_6_1_5  2.3590386112375716
    bori_0_6_2  ori_onehot_0_6  1
    bori_0_6_2  flow_in_0_5_2  -1
    bori_0_6_2  flow_out_0_6_2  -1
    bori_0_6_2  cone_0_1_6_2_0  2.722436070859129
    bori_0_6_2  cone_0_1_6_2_5  2.291
    bori_0_6_3  ori_onehot_0_6  1
    bori_0_6_3  flow_in_0_5_3  -1
    bori_0_6_3  flow_out_0_6_3  -1
    bori_0_6_3  cone_0_1_6_3_0  2.5833464174210414
    bori_0_6_3  cone_0_1_6_3_5  2.999038611237573
    bori_0_6_4  ori_onehot_0_6  1
    bori_0_6_4  flow_in_0_5_4  -1
    bori_0_6_4  flow_out_0_6_4  -1
    bori_0_6_4  cone_0_1_6_4_0  1.8109999999999997
    bori_0_6_4  cone_0_1_6_4_5  2.9624360708591295
    bori_0_6_5  ori_onehot_0_6  1
    bori_0_6_5  flow_in_0_5_5  -1
    bori_0_6_5  flow_out_0_6_5  -1
    bori_0_6_5  cone_0_1_6_5_0  1.9433464174210413
    bori_0_6_5  cone_0_1_6_5_5  2.1910000000000003
    bori_0_6_6  ori_onehot_0_6  1
    bori_0_6_6  flow_in_0_5_6  -1
    bori_0_6_6  flow_out_0_6_6  -1
    bori_0_6_6  cone_0_1_6_6_0  1.613923554015046
    bori_0_6_6  cone_0_1_6_6_4  0.11157794517579989
    bori_0_6_6  cone_0_1_6_6_5  2.722436070859129
    bori_0_6_7  ori_onehot_0_6  1
    bori_0_6_7  flow_in_0_5_7  -1
    bori_0_6_7  flow_out_0_6_7  -1
    bori_0_6_7  cone_0_1_6_7_0  0.9109999999999998
    bori_0_6_7  cone_0_1_6_7_2  0.11157794517579811
    bori_0_6_7  cone_0_1_6_7_3  0.28685793247266744
    bori_0_6_7  cone_0_1_6_7_4  0.2683987413444151
    bori_0_6_7  cone_0_1_6_7_5  2.5833464174210423
    bori_0_6_8  ori_onehot_0_6  1
    bori_0_6_8  flow_in_0_5_8  -1
    bori_0_6_8  flow_out_0_6_8  -1
    bori_0_6_8  cone_0_1_6_8_0  1.8539235540150463
    bori_0_6_8  cone_0_1_6_8_1  0.286857932472667
    bori_0_6_8  cone_0_1_6_8_2  0.26839874134441466
    bori_0_6_8  cone_0_1_6_8_3  0.05745833516118015
    bori_0_6_8  cone_0_1_6_8_5  1.8109999999999997
    bori_0_6_9  ori_onehot_0_6  1
    bori_0_6_9  flow_in_0_5_9  -1
    bori_0_6_9  flow_out_0_6_9  -1
    bori_0_6_9  cone_0_1_6_9_0  2.3590386112375725
    bori_0_6_9  cone_0_1_6_9_1  0.05745833516118015
    bori_0_6_9  cone_0_1_6_9_5  1.9433464174210417
    bori_0_6_10  ori_onehot_0_6  1
    bori_0_6_10  flow_in_0_5_10  -1
    bori_0_6_10  flow_out_0_6_10  -1
    bori_0_6_10  cone_0_1_6_10_0  2.2910000000000004
    bori_0_6_10  cone_0_1_6_10_5  1.6139235540150476
    bori_0_6_11  ori_onehot_0_6  1
    bori_0_6_11  flow_in_0_5_11  -1
    bori_0_6_11  flow_out_0_6_11  -1
    bori_0_6_11  cone_0_1_6_11_0  2.999038611237572
    bori_0_6_11  cone_0_1_6_11_5  0.9109999999999998
    bori_0_7_0  ori_onehot_0_7  1
    bori_0_7_0  flow_in_0_6_0  -1
    bori_0_7_0  flow_out_0_7_0  -1
    bori_0_7_0  cone_0_1_7_0_0  2.962436070859128
    bori_0_7_0  cone_0_1_7_0_5  1.8539235540150463
    bori_0_7_1  ori_onehot_0_7  1
    bori_0_7_1  flow_in_0_6_1  -1
    bori_0_7_1  flow_out_0_7_1  -1
    bori_0_7_1  cone_0_1_7_1_0  2.1910000000000003
    bori_0_7_1  cone_0_1_7_1_5  2.3590386112375716
    bori_0_7_2  ori_onehot_0_7  1
    bori_0_7_2  flow_in_0_6_2  -1
    bori_0_7_2  flow_out_0_7_2  -1
    bori_0_7_2  cone_0_1_7_2_0  2.722436070859129
    bori_0_7_2  cone_0_1_7_2_5  2.291
    bori_0_7_3  ori_onehot_0_7  1
    bori_0_7_3  flow_in_0_6_3  -1
    bori_0_7_3  flow_out_0_7_3  -1
    bori_0_7_3  cone_0_1_7_3_0  2.5833464174210414
    bori_0_7_3  cone_0_1_7_3_5  2.999038611237573
    bori_0_7_4  ori_onehot_0_7  1
    bori_0_7_4  flow_in_0_6_4  -1
    bori_0_7_4  flow_out_0_7_4  -1
    bori_0_7_4  cone_0_1_7_4_0  1.8109999999999997
    bori_0_7_4  cone_0_1_7_4_5  2.9624360708591295
    bori_0_7_5  ori_onehot_0_7  1
    bori_0_7_5  flow_in_0_6_5  -1
    bori_0_7_5  flow_out_0_7_5  -1
    bori_0_7_5  cone_0_1_7_5_0  1.9433464174210413
    bori_0_7_5  cone_0_1_7_5_5  2.1910000000000003
    bori_0_7_6  ori_onehot_0_7  1
    bori_0_7_6  flow_in_0_6_6  -1
    bori_0_7_6  flow_out_0_7_6  -1
    bori_0_7_6  cone_0_1_7_6_0  1.613923554015046
    bori_0_7_6  cone_0_1_7_6_4  0.11157794517579989
    bori_0_7_6  cone_0_1_7_6_5  2.722436070859129
    bori_0_7_7  ori_onehot_0_7  1
    bori_0_7_7  flow_in_0_6_7  -1
    bori_0_7_7  flow_out_0_7_7  -1
    bori_0_7_7  cone_0_1_7_7_0  0.9109999999999998
    bori_0_7_7  cone_0_1_7_7_2  0.11157794517579811
    bori_0_7_7  cone_0_1_7_7_3  0.28685793247266744
    bori_0_7_7  cone_0_1_7_7_4  0.2683987413444151
    bori_0_7_7  cone_0_1_7_7_5  2.5833464174210423
    bori_0_7_8  ori_onehot_0_7  1
    bori_0_7_8  flow_in_0_6_8  -1
    bori_0_7_8  flow_out_0_7_8  -1
    bori_0_7_8  cone_0_1_7_8_0  1.8539235540150463
    bori_0_7_8  cone_0_1_7_8_1  0.286857932472667
    bori_0_7_8  cone_0_1_7_8_2  0.26839874134441466
    bori_0_7_8  cone_0_1_7_8_3  0.05745833516118015
    bori_0_7_8  cone_0_1_7_8_5  1.8109999999999997
    bori_0_7_9  ori_onehot_0_7  1
    bori_0_7_9  flow_in_0_6_9  -1
    bori_0_7_9  flow_out_0_7_9  -1
    bori_0_7_9  cone_0_1_7_9_0  2.3590386112375725
    bori_0_7_9  cone_0_1_7_9_1  0.05745833516118015
    bori_0_7_9  cone_0_1_7_9_5  1.9433464174210417
    bori_0_7_10  ori_onehot_0_7  1
    bori_0_7_10  flow_in_0_6_10  -1
    bori_0_7_10  flow_out_0_7_10  -1
    bori_0_7_10  cone_0_1_7_10_0  2.2910000000000004
    bori_0_7_10  cone_0_1_7_10_5  1.6139235540150476
    bori_0_7_11  ori_onehot_0_7  1
    bori_0_7_11  flow_in_0_6_11  -1
    bori_0_7_11  flow_out_0_7_11  -1
    bori_0_7_11  cone_0_1_7_11_0  2.999038611237572
    bori_0_7_11  cone_0_1_7_11_5  0.9109999999999998
    bori_0_8_0  ori_onehot_0_8  1
    bori_0_8_0  flow_in_0_7_0  -1
    bori_0_8_0  flow_out_0_8_0  -1
    bori_0_8_0  cone_0_1_8_0_0  2.962436070859128
    bori_0_8_0  cone_0_1_8_0_5  1.8539235540150463
    bori_0_8_1  ori_onehot_0_8  1
    bori_0_8_1  flow_in_0_7_1  -1
    bori_0_8_1  flow_out_0_8_1  -1
    bori_0_8_1  cone_0_1_8_1_0  2.1910000000000003
    bori_0_8_1  cone_0_1_8_1_5  2.3590386112375716
    bori_0_8_2  ori_onehot_0_8  1
    bori_0_8_2  flow_in_0_7_2  -1
    bori_0_8_2  flow_out_0_8_2  -1
    bori_0_8_2  cone_0_1_8_2_0  2.722436070859129
    bori_0_8_2  cone_0_1_8_2_5  2.291
    bori_0_8_3  ori_onehot_0_8  1
    bori_0_8_3  flow_in_0_7_3  -1
    bori_0_8_3  flow_out_0_8_3  -1
    bori_0_8_3  cone_0_1_8_3_0  2.5833464174210414
    bori_0_8_3  cone_0_1_8_3_5  2.999038611237573
    bori_0_8_4  ori_onehot_0_8  1
    bori_0_8_4  flow_in_0_7_4  -1
    bori_0_8_4  flow_out_0_8_4  -1
    bori_0_8_4  cone_0_1_8_4_0  1.8109999999999997
    bori_0_8_4  cone_0_1_8_4_5  2.9624360708591295
    bori_0_8_5  ori_onehot_0_8  1
    bori_0_8_5  flow_in_0_7_5  -1
    bori_0_8_5  flow_out_0_8_5  -1
    bori_0_8_5  cone_0_1_8_5_0  1.9433464174210413
    bori_0_8_5  cone_0_1_8_5_5  2.1910000000000003
    bori_0_8_6  ori_onehot_0_8  1
    bori_0_8_6  flow_in_0_7_6  -1
    bori_0_8_6  flow_out_0_8_6  -1
    bori_0_8_6  cone_0_1_8_6_0  1.613923554015046
    bori_0_8_6  cone_0_1_8_6_4  0.11157794517579989
    bori_0_8_6  cone_0_1_8_6_5  2.722436070859129
    bori_0_8_7  ori_onehot_0_8  1
    bori_0_8_7  flow_in_0_7_7  -1
    bori_0_8_7  flow_out_0_8_7  -1
    bori_0_8_7  cone_0_1_8_7_0  0.9109999999999998
    bori_0_8_7  cone_0_1_8_7_2  0.11157794517579811
    bori_0_8_7  cone_0_1_8_7_3  0.28685793247266744
    bori_0_8_7  cone_0_1_8_7_4  0.2683987413444151
    bori_0_8_7  cone_0_1_8_7_5  2.5833464174210423
    bori_0_8_8  ori_onehot_0_8  1
    bori_0_8_8  flow_in_0_7_8  -1
    bori_0_8_8  flow_out_0_8_8  -1
    bori_0_8_8  cone_0_1_8_8_0  1.8539235540150463
    bori_0_8_8  cone_0_1_8_8_1  0.286857932472667
    bori_0_8_8  cone_0_1_8_8_2  0.26839874134441466
    bori_0_8_8  cone_0_1_8_8_3  0.05745833516118015
    bori_0_8_8  cone_0_1_8_8_5  1.8109999999999997
    bori_0_8_9  ori_onehot_0_8  1
    bori_0_8_9  flow_in_0_7_9  -1
    bori_0_8_9  flow_out_0_8_9  -1
    bori_0_8_9  cone_0_1_8_9_0  2.3590386112375725
    bori_0_8_9  cone_0_1_8_9_1  0.05745833516118015
    bori_0_8_9  cone_0_1_8_9_5  1.9433464174210417
    bori_0_8_10  ori_onehot_0_8  1
    bori_0_8_10  flow_in_0_7_10  -1
    bori_0_8_10  flow_out_0_8_10  -1
    bori_0_8_10  cone_0_1_8_10_0  2.2910000000000004
    bori_0_8_10  cone_0_1_8_10_5  1.6139235540150476
    bori_0_8_11  ori_onehot_0_8  1
    bori_0_8_11  flow_in_0_7_11  -1
    bori_0_8_11  flow_out_0_8_11  -1
    bori_0_8_11  cone_0_1_8_11_0  2.999038611237572
    bori_0_8_11  cone_0_1_8_11_5  0.9109999999999998
    bori_0_9_0  ori_onehot_0_9  1
    bori_0_9_0  flow_in_0_8_0  -1
    bori_0_9_0  flow_out_0_9_0  -1
    bori_0_9_0  cone_0_1_9_0_0  2.962436070859128
    bori_0_9_0  cone_0_1_9_0_5  1.8539235540150463
    bori_0_9_1  ori_onehot_0_9  1
    bori_0_9_1  flow_in_0_8_1  -1
    bori_0_9_1  flow_out_0_9_1  -1
    bori_0_9_1  cone_0_1_9_1_0  2.1910000000000003
    bori_0_9_1  cone_0_1_9_1_5  2.3590386112375716
    bori_0_9_2  ori_onehot_0_9  1
    bori_0_9_2  flow_in_0_8_2  -1
    bori_0_9_2  flow_out_0_9_2  -1
    bori_0_9_2  cone_0_1_9_2_0  2.722436070859129
    bori_0_9_2  cone_0_1_9_2_5  2.291
    bori_0_9_3  ori_onehot_0_9  1
    bori_0_9_3  flow_in_0_8_3  -1
    bori_0_9_3  flow_out_0_9_3  -1
    bori_0_9_3  cone_0_1_9_3_0  2.5833464174210414
    bori_0_9_3  cone_0_1_9_3_5  2.999038611237573
    bori_0_9_4  ori_onehot_0_9  1
    bori_0_9_4  flow_in_0_8_4  -1
    bori_0_9_4  flow_out_0_9_4  -1
    bori_0_9_4  cone_0_1_9_4_0  1.8109999999999997
    bori_0_9_4  cone_0_1_9_4_5  2.9624360708591295
    bori_0_9_5  ori_onehot_0_9  1
    bori_0_9_5  flow_in_0_8_5  -1
    bori_0_9_5  flow_out_0_9_5  -1
    bori_0_9_5  cone_0_1_9_5_0  1.9433464174210413
    bori_0_9_5  cone_0_1_9_5_5  2.1910000000000003
    bori_0_9_6  ori_onehot_0_9  1
    bori_0_9_6  flow_in_0_8_6  -1
    bori_0_9_6  flow_out_0_9_6  -1
    bori_0_9_6  cone_0_1_9_6_0  1.613923554015046
    bori_0_9_6  cone_0_1_9_6_4  0.11157794517579989
    bori_0_9_6  cone_0_1_9_6_5  2.722436070859129
    bori_0_9_7  ori_onehot_0_9  1
    bori_0_9_7  flow_in_0_8_7  -1
    bori_0_9_7  flow_out_0_9_7  -1
    bori_0_9_7  cone_0_1_9_7_0  0.9109999999999998
    bori_0_9_7  cone_0_1_9_7_2  0.11157794517579811
    bori_0_9_7  cone_0_1_9_7_3  0.28685793247266744
    bori_0_9_7  cone_0_1_9_7_4  0.2683987413444151
    bori_0_9_7  cone_0_1_9_7_5  2.5833464174210423
    bori_0_9_8  ori_onehot_0_9  1
    bori_0_9_8  flow_in_0_8_8  -1
    bori_0_9_8  flow_out_0_9_8  -1
    bori_0_9_8  cone_0_1_9_8_0  1.8539235540150463
    bori_0_9_8  cone_0_1_9_8_1  0.286857932472667
    bori_0_9_8  cone_0_1_9_8_2  0.26839874134441466
    bori_0_9_8  cone_0_1_9_8_3  0.05745833516118015
    bori_0_9_8  cone_0_1_9_8_5  1.8109999999999997
    bori_0_9_9  ori_onehot_0_9  1
    bori_0_9_9  flow_in_0_8_9  -1
    bori_0_9_9  flow_out_0_9_9  -1
    bori_0_9_9  cone_0_1_9_9_0  2.3590386112375725
    bori_0_9_9  cone_0_1_9_9_1  0.05745833516118015
    bori_0_9_9  cone_0_1_9_9_5  1.9433464174210417
    bori_0_9_10  ori_onehot_0_9  1
    bori_0_9_10  flow_in_0_8_10  -1
    bori_0_9_10  flow_out_0_9_10  -1
    bori_0_9_10  cone_0_1_9_10_0  2.2910000000000004
    bori_0_9_10  cone_0_1_9_10_5  1.6139235540150476
    bori_0_9_11  ori_onehot_0_9  1
    bori_0_9_11  flow_in_0_8_11  -1
    bori_0_9_11  flow_out_0_9_11  -1
    bori_0_9_11  cone_0_1_9_11_0  2.999038611237572
    bori_0_9_11  cone_0_1_9_11_5  0.9109999999999998
    bori_0_10_0  ori_onehot_0_10  1
    bori_0_10_0  flow_in_0_9_0  -1
    bori_0_10_0  flow_out_0_10_0  -1
    bori_0_10_0  cone_0_1_10_0_0  2.962436070859128
    bori_0_10_0  cone_0_1_10_0_5  1.8539235540150463
    bori_0_10_1  ori_onehot_0_10  1
    bori_0_10_1  flow_in_0_9_1  -1
    bori_0_10_1  flow_out_0_10_1  -1
    bori_0_10_1  cone_0_1_10_1_0  2.1910000000000003
    bori_0_10_1  cone_0_1_10_1_5  2.3590386112375716
    bori_0_10_2  ori_onehot_0_10  1
    bori_0_10_2  flow_in_0_9_2  -1
    bori_0_10_2  flow_out_0_10_2  -1
    bori_0_10_2  cone_0_1_10_2_0  2.722436070859129
    bori_0_10_2  cone_0_1_10_2_5  2.291
    bori_0_10_3  ori_onehot_0_10  1
    bori_0_10_3  flow_in_0_9_3  -1
    bori_0_10_3  flow_out_0_10_3  -1
    bori_0_10_3  cone_0_1_10_3_0  2.5833464174210414
    bori_0_10_3  cone_0_1_10_3_5  2.999038611237573
    bori_0_10_4  ori_onehot_0_10  1
    bori_0_10_4  flow_in_0_9_4  -1
    bori_0_10_4  flow_out_0_10_4  -1
    bori_0_10_4  cone_0_1_10_4_0  1.8109999999999997
    bori_0_10_4  cone_0_1_10_4_5  2.9624360708591295
    bori_0_10_5  ori_onehot_0_10  1
    bori_0_10_5  flow_in_0_9_5  -1
    bori_0_10_5  flow_out_0_10_5  -1
    bori_0_10_5  cone_0_1_10_5_0  1.9433464174210413
    bori_0_10_5  cone_0_1_10_5_5  2.1910000000000003
    bori_0_10_6  ori_onehot_0_10  1
    bori_0_10_6  flow_in_0_9_6  -1
    bori_0_10_6  flow_out_0_10_6  -1
    bori_0_10_6  cone_0_1_10_6_0  1.613923554015046
    bori_0_10_6  cone_0_1_10_6_4  0.11157794517579989
    bori_0_10_6  cone_0_1_10_6_5  2.722436070859129
    bori_0_10_7  ori_onehot_0_10  1
    bori_0_10_7  flow_in_0_9_7  -1
    bori_0_10_7  flow_out_0_10_7  -1
    bori_0_10_7  cone_0_1_10_7_0  0.9109999999999998
    bori_0_10_7  cone_0_1_10_7_2  0.11157794517579811
    bori_0_10_7  cone_0_1_10_7_3  0.28685793247266744
    bori_0_10_7  cone_0_1_10_7_4  0.2683987413444151
    bori_0_10_7  cone_0_1_10_7_5  2.5833464174210423
    bori_0_10_8  ori_onehot_0_10  1
    bori_0_10_8  flow_in_0_9_8  -1
    bori_0_10_8  flow_out_0_10_8  -1
    bori_0_10_8  cone_0_1_10_8_0  1.8539235540150463
    bori_0_10_8  cone_0_1_10_8_1  0.286857932472667
    bori_0_10_8  cone_0_1_10_8_2  0.26839874134441466
    bori_0_10_8  cone_0_1_10_8_3  0.05745833516118015
    bori_0_10_8  cone_0_1_10_8_5  1.8109999999999997
    bori_0_10_9  ori_onehot_0_10  1
    bori_0_10_9  flow_in_0_9_9  -1
    bori_0_10_9  flow_out_0_10_9  -1
    bori_0_10_9  cone_0_1_10_9_0  2.3590386112375725
    bori_0_10_9  cone_0_1_10_9_1  0.05745833516118015
    bori_0_10_9  cone_0_1_10_9_5  1.9433464174210417
    bori_0_10_10  ori_onehot_0_10  1
    bori_0_10_10  flow_in_0_9_10  -1
    bori_0_10_10  flow_out_0_10_10  -1
    bori_0_10_10  cone_0_1_10_10_0  2.2910000000000004
    bori_0_10_10  cone_0_1_10_10_5  1.6139235540150476
    bori_0_10_11  ori_onehot_0_10  1
    bori_0_10_11  flow_in_0_9_11  -1
    bori_0_10_11  flow_out_0_10_11  -1
    bori_0_10_11  cone_0_1_10_11_0  2.999038611237572
    bori_0_10_11  cone_0_1_10_11_5  0.9109999999999998
    bori_0_11_0  ori_onehot_0_11  1
    bori_0_11_0  flow_in_0_10_0  -1
    bori_0_11_0  flow_out_0_11_0  -1
    bori_0_11_0  cone_0_1_11_0_0  2.962436070859128
    bori_0_11_0  cone_0_1_11_0_5  1.8539235540150463
    bori_0_11_1  ori_onehot_0_11  1
    bori_0_11_1  flow_in_0_10_1  -1
    bori_0_11_1  flow_out_0_11_1  -1
    bori_0_11_1  cone_0_1_11_1_0  2.1910000000000003
    bori_0_11_1  cone_0_1_11_1_5  2.3590386112375716
    bori_0_11_2  ori_onehot_0_11  1
    bori_0_11_2  flow_in_0_10_2  -1
    bori_0_11_2  flow_out_0_11_2  -1
    bori_0_11_2  cone_0_1_11_2_0  2.722436070859129
    bori_0_11_2  cone_0_1_11_2_5  2.291
    bori_0_11_3  ori_onehot_0_11  1
    bori_0_11_3  flow_in_0_10_3  -1
    bori_0_11_3  flow_out_0_11_3  -1
    bori_0_11_3  cone_0_1_11_3_0  2.5833464174210414
    bori_0_11_3  cone_0_1_11_3_5  2.999038611237573
    bori_0_11_4  ori_onehot_0_11  1
    bori_0_11_4  flow_in_0_10_4  -1
    bori_0_11_4  flow_out_0_11_4  -1
    bori_0_11_4  cone_0_1_11_4_0  1.8109999999999997
    bori_0_11_4  cone_0_1_11_4_5  2.9624360708591295
    bori_0_11_5  ori_onehot_0_11  1
    bori_0_11_5  flow_in_0_10_5  -1
    bori_0_11_5  flow_out_0_11_5  -1
    bori_0_11_5  cone_0_1_11_5_0  1.9433464174210413
    bori_0_11_5  cone_0_1_11_5_5  2.1910000000000003
    bori_0_11_6  ori_onehot_0_11  1
    bori_0_11_6  flow_in_0_10_6  -1
    bori_0_11_6  flow_out_0_11_6  -1
    bori_0_11_6  cone_0_1_11_6_0  1.613923554015046
    bori_0_11_6  cone_0_1_11_6_4  0.11157794517579989
    bori_0_11_6  cone_0_1_11_6_5  2.722436070859129
    bori_0_11_7  ori_onehot_0_11  1
    bori_0_11_7  flow_in_0_10_7  -1
    bori_0_11_7  flow_out_0_11_7  -1
    bori_0_11_7  cone_0_1_11_7_0  0.9109999999999998
    bori_0_11_7  cone_0_1_11_7_2  0.11157794517579811
    bori_0_11_7  cone_0_1_11_7_3  0.28685793247266744
    bori_0_11_7  cone_0_1_11_7_4  0.2683987413444151
    bori_0_11_7  cone_0_1_11_7_5  2.5833464174210423
    bori_0_11_8  ori_onehot_0_11  1
    bori_0_11_8  flow_in_0_10_8  -1
    bori_0_11_8  flow_out_0_11_8  -1
    bori_0_11_8  cone_0_1_11_8_0  1.8539235540150463
    bori_0_11_8  cone_0_1_11_8_1  0.286857932472667
    bori_0_11_8  cone_0_1_11_8_2  0.26839874134441466
    bori_0_11_8  cone_0_1_11_8_3  0.05745833516118015
    bori_0_11_8  cone_0_1_11_8_5  1.8109999999999997
    bori_0_11_9  ori_onehot_0_11  1
    bori_0_11_9  flow_in_0_10_9  -1
    bori_0_11_9  flow_out_0_11_9  -1
    bori_0_11_9  cone_0_1_11_9_0  2.3590386112375725
    bori_0_11_9  cone_0_1_11_9_1  0.05745833516118015
    bori_0_11_9  cone_0_1_11_9_5  1.9433464174210417
    bori_0_11_10  ori_onehot_0_11  1
    bori_0_11_10  flow_in_0_10_10  -1
    bori_0_11_10  flow_out_0_11_10  -1
    bori_0_11_10  cone_0_1_11_10_0  2.2910000000000004
    bori_0_11_10  cone_0_1_11_10_5  1.6139235540150476
    bori_0_11_11  ori_onehot_0_11  1
    bori_0_11_11  flow_in_0_10_11  -1
    bori_0_11_11  flow_out_0_11_11  -1
    bori_0_11_11  cone_0_1_11_11_0  2.999038611237572
    bori_0_11_11  cone_0_1_11_11_5  0.9109999999999998
    bori_0_12_0  ori_onehot_0_12  1
    bori_0_12_0  flow_in_0_11_0  -1
    bori_0_12_0  cone_0_1_12_0_0  2.962436070859128
    bori_0_12_0  cone_0_1_12_0_5  1.8539235540150463
    bori_0_12_1  ori_onehot_0_12  1
    bori_0_12_1  flow_in_0_11_1  -1
    bori_0_12_1  cone_0_1_12_1_0  2.1910000000000003
    bori_0_12_1  cone_0_1_12_1_5  2.3590386112375716
    bori_0_12_2  ori_onehot_0_12  1
    bori_0_12_2  flow_in_0_11_2  -1
    bori_0_12_2  cone_0_1_12_2_0  2.722436070859129
    bori_0_12_2  cone_0_1_12_2_5  2.291
    bori_0_12_3  ori_onehot_0_12  1
    bori_0_12_3  flow_in_0_11_3  -1
    bori_0_12_3  cone_0_1_12_3_0  2.5833464174210414
    bori_0_12_3  cone_0_1_12_3_5  2.999038611237573
    bori_0_12_4  ori_onehot_0_12  1
    bori_0_12_4  flow_in_0_11_4  -1
    bori_0_12_4  cone_0_1_12_4_0  1.8109999999999997
    bori_0_12_4  cone_0_1_12_4_5  2.9624360708591295
    bori_0_12_5  ori_onehot_0_12  1
    bori_0_12_5  flow_in_0_11_5  -1
    bori_0_12_5  cone_0_1_12_5_0  1.9433464174210413
    bori_0_12_5  cone_0_1_12_5_5  2.1910000000000003
    bori_0_12_6  ori_onehot_0_12  1
    bori_0_12_6  flow_in_0_11_6  -1
    bori_0_12_6  cone_0_1_12_6_0  1.613923554015046
    bori_0_12_6  cone_0_1_12_6_4  0.11157794517579989
    bori_0_12_6  cone_0_1_12_6_5  2.722436070859129
    bori_0_12_7  ori_onehot_0_12  1
    bori_0_12_7  flow_in_0_11_7  -1
    bori_0_12_7  cone_0_1_12_7_0  0.9109999999999998
    bori_0_12_7  cone_0_1_12_7_2  0.11157794517579811
    bori_0_12_7  cone_0_1_12_7_3  0.28685793247266744
    bori_0_12_7  cone_0_1_12_7_4  0.2683987413444151
    bori_0_12_7  cone_0_1_12_7_5  2.5833464174210423
    bori_0_12_8  ori_onehot_0_12  1
    bori_0_12_8  flow_in_0_11_8  -1
    bori_0_12_8  cone_0_1_12_8_0  1.8539235540150463
    bori_0_12_8  cone_0_1_12_8_1  0.286857932472667
    bori_0_12_8  cone_0_1_12_8_2  0.26839874134441466
    bori_0_12_8  cone_0_1_12_8_3  0.05745833516118015
    bori_0_12_8  cone_0_1_12_8_5  1.8109999999999997
    bori_0_12_9  ori_onehot_0_12  1
    bori_0_12_9  flow_in_0_11_9  -1
    bori_0_12_9  cone_0_1_12_9_0  2.3590386112375725
    bori_0_12_9  cone_0_1_12_9_1  0.05745833516118015
    bori_0_12_9  cone_0_1_12_9_5  1.9433464174210417
    bori_0_12_10  ori_onehot_0_12  1
    bori_0_12_10  flow_in_0_11_10  -1
    bori_0_12_10  cone_0_1_12_10_0  2.2910000000000004
    bori_0_12_10  cone_0_1_12_10_5  1.6139235540150476
    bori_0_12_11  ori_onehot_0_12  1
    bori_0_12_11  flow_in_0_11_11  -1
    bori_0_12_11  cone_0_1_12_11_0  2.999038611237572
    bori_0_12_11  cone_0_1_12_11_5  0.9109999999999998
    MARKER0001  'MARKER'  'INTEND'
    a_0_0     sigma_def_0_0  -8
    a_0_0     speed_update_0_0  -4
    sigma_0_0  sigma_def_0_0  1
    dx_0_0    dx_def_0_0  1
    dy_0_0    dy_def_0_0  1
    a_0_1     sigma_def_0_1  -8
    a_0_1     speed_update_0_1  -4
    sigma_0_1  sigma_def_0_1  1
    dx_0_1    dx_def_0_1  1
    dy_0_1    dy_def_0_1  1
    a_0_2     sigma_def_0_2  -8
    a_0_2     speed_update_0_2  -4
    sigma_0_2  sigma_def_0_2  1
    dx_0_2    dx_def_0_2  1
    dy_0_2    dy_def_0_2  1
    a_0_3     sigma_def_0_3  -8
    a_0_3     speed_update_0_3  -4
    sigma_0_3  sigma_def_0_3  1
    dx_0_3    dx_def_0_3  1
    dy_0_3    dy_def_0_3  1
    a_0_4     sigma_def_0_4  -8
    a_0_4     speed_update_0_4  -4
    sigma_0_4  sigma_def_0_4  1
    dx_0_4    dx_def_0_4  1
    dy_0_4    dy_def_0_4  1
    a_0_5     sigma_def_0_5  -8
    a_0_5     speed_update_0_5  -4
    sigma_0_5  sigma_def_0_5  1
    dx_0_5    dx_def_0_5  1
    dy_0_5    dy_def_0_5  1
    a_0_6     sigma_def_0_6  -8
    a_0_6     speed_update_0_6  -4
    sigma_0_6  sigma_def_0_6  1
    dx_0_6    dx_def_0_6  1
    dy_0_6    dy_def_0_6  1
    a_0_7     sigma_def_0_7  -8
    a_0_7     speed_update_0_7  -4
    sigma_0_7  sigma_def_0_7  1
    dx_0_7    dx_def_0_7  1
    dy_0_7    dy_def_0_7  1
    a_0_8     sigma_def_0_8  -8
    a_0_8     speed_update_0_8  -4
    sigma_0_8  sigma_def_0_8  1
    dx_0_8    dx_def_0_8  1
    dy_0_8    dy_def_0_8  1
    a_0_9     sigma_def_0_9  -8
    a_0_9     speed_update_0_9  -4
    sigma_0_9  sigma_def_0_9  1
    dx_0_9    dx_def_0_9  1
    dy_0_9    dy_def_0_9  1
    a_0_10    sigma_def_0_10  -8
    a_0_10    speed_update_0_10  -4
    sigma_0_10  sigma_def_0_10  1
    dx_0_10   dx_def_0_10  1
    dy_0_10   dy_def_0_10  1
    a_0_11    sigma_def_0_11  -8
    a_0_11    speed_update_0_11  -4
    sigma_0_11  sigma_def_0_11  1
    dx_0_11   dx_def_0_11  1
    dy_0_11   dy_def_0_11  1
    rx_1_0    dx_def_1_0  1
    ry_1_0    dy_def_1_0  1
    xi_1_0    sigma_def_1_0  -4
    xi_1_0    speed_update_1_0  -1
    rx_1_1    dx_def_1_0  -1
    rx_1_1    dx_def_1_1  1
    rx_1_1    cone_0_1_1_0_0  -0.4999999999999998
    rx_1_1    cone_0_1_1_0_5  -0.4999999999999998
    rx_1_1    cone_0_1_1_1_5  -0.8660254037844385
    rx_1_1    cone_0_1_1_2_0  0.4999999999999999
    rx_1_1    cone_0_1_1_2_5  -1
    rx_1_1    cone_0_1_1_3_0  0.8660254037844387
    rx_1_1    cone_0_1_1_3_5  -0.8660254037844385
    rx_1_1    cone_0_1_1_4_0  1
    rx_1_1    cone_0_1_1_4_5  -0.5000000000000003
    rx_1_1    cone_0_1_1_5_0  0.8660254037844384
    rx_1_1    cone_0_1_1_6_0  0.4999999999999998
    rx_1_1    cone_0_1_1_6_4  -0.9238795325112864
    rx_1_1    cone_0_1_1_6_5  0.5000000000000002
    rx_1_1    cone_0_1_1_7_2  -0.9238795325112867
    rx_1_1    cone_0_1_1_7_3  -0.793353340291236
    rx_1_1    cone_0_1_1_7_4  -0.6087614290087191
    rx_1_1    cone_0_1_1_7_5  0.8660254037844384
    rx_1_1    cone_0_1_1_8_0  -0.4999999999999998
    rx_1_1    cone_0_1_1_8_1  -0.793353340291236
    rx_1_1    cone_0_1_1_8_2  -0.6087614290087194
    rx_1_1    cone_0_1_1_8_3  -0.3826834323650912
    rx_1_1    cone_0_1_1_8_5  1
    rx_1_1    cone_0_1_1_9_0  -0.8660254037844384
    rx_1_1    cone_0_1_1_9_1  -0.3826834323650911
    rx_1_1    cone_0_1_1_9_5  0.8660254037844389
    rx_1_1    cone_0_1_1_10_0  -1
    rx_1_1    cone_0_1_1_10_5  0.5000000000000006
    rx_1_1    cone_0_1_1_11_0  -0.8660254037844389
    rx_1_1    sweep_0_1_0_xp_2  1
    rx_1_1    sweep_0_1_1_xp_0  1
    rx_1_1    sweep_0_1_1_xp_1  1
    rx_1_1    sweep_0_1_1_xn_0  -1
    rx_1_1    sweep_0_1_1_xn_1  -1
    rx_1_1    target_0_1_1  1
    rx_1_1    target_0_1_3  -1
    ry_1_1    dy_def_1_0  -1
    ry_1_1    dy_def_1_1  1
    ry_1_1    cone_0_1_1_0_0  -0.8660254037844387
    ry_1_1    cone_0_1_1_0_5  0.8660254037844387
    ry_1_1    cone_0_1_1_1_0  -1
    ry_1_1    cone_0_1_1_1_5  0.5000000000000001
    ry_1_1    cone_0_1_1_2_0  -0.8660254037844387
    ry_1_1    cone_0_1_1_3_0  -0.4999999999999998
    ry_1_1    cone_0_1_1_3_5  -0.5000000000000003
    ry_1_1    cone_0_1_1_4_5  -0.8660254037844385
    ry_1_1    cone_0_1_1_5_0  0.5000000000000004
    ry_1_1    cone_0_1_1_5_5  -1
    ry_1_1    cone_0_1_1_6_0  0.8660254037844387
    ry_1_1    cone_0_1_1_6_4  -0.3826834323650906
    ry_1_1    cone_0_1_1_6_5  -0.8660254037844386
    ry_1_1    cone_0_1_1_7_0  1
    ry_1_1    cone_0_1_1_7_2  -0.3826834323650897
    ry_1_1    cone_0_1_1_7_3  -0.6087614290087194
    ry_1_1    cone_0_1_1_7_4  -0.7933533402912364
    ry_1_1    cone_0_1_1_7_5  -0.5000000000000006
    ry_1_1    cone_0_1_1_8_0  0.8660254037844387
    ry_1_1    cone_0_1_1_8_1  -0.6087614290087197
    ry_1_1    cone_0_1_1_8_2  -0.7933533402912362
    ry_1_1    cone_0_1_1_8_3  -0.9238795325112862
    ry_1_1    cone_0_1_1_9_0  0.5000000000000006
    ry_1_1    cone_0_1_1_9_1  -0.9238795325112862
    ry_1_1    cone_0_1_1_9_5  0.4999999999999994
    ry_1_1    cone_0_1_1_10_5  0.8660254037844384
    ry_1_1    cone_0_1_1_11_0  -0.4999999999999994
    ry_1_1    cone_0_1_1_11_5  1
    ry_1_1    sweep_0_1_0_yp_2  1
    ry_1_1    sweep_0_1_1_yp_0  1
    ry_1_1    sweep_0_1_1_yp_1  1
    ry_1_1    sweep_0_1_1_yn_0  -1
    ry_1_1    sweep_0_1_1_yn_1  -1
    ry_1_1    target_0_1_0  -1
    ry_1_1    target_0_1_2  1
    xi_1_1    speed_update_1_0  1
    xi_1_1    sigma_def_1_1  -4
    xi_1_1    speed_update_1_1  -1
    xi_1_1    lead_x_up_1_1_0  -2
    xi_1_1    lead_x_lo_1_1_0  2
    xi_1_1    lead_x_up_1_1_1  -1.7320508075688774
    xi_1_1    lead_x_lo_1_1_1  1.7320508075688774
    xi_1_1    lead_y_up_1_1_1  -0.9999999999999999
    xi_1_1    lead_y_lo_1_1_1  0.9999999999999999
    xi_1_1    lead_x_up_1_1_2  -1.0000000000000002
    xi_1_1    lead_x_lo_1_1_2  1.0000000000000002
    xi_1_1    lead_y_up_1_1_2  -1.7320508075688772
    xi_1_1    lead_y_lo_1_1_2  1.7320508075688772
    xi_1_1    lead_y_up_1_1_3  -2
    xi_1_1    lead_y_lo_1_1_3  2
    xi_1_1    lead_x_up_1_1_4  0.9999999999999996
    xi_1_1    lead_x_lo_1_1_4  -0.9999999999999996
    xi_1_1    lead_y_up_1_1_4  -1.7320508075688774
    xi_1_1    lead_y_lo_1_1_4  1.7320508075688774
    xi_1_1    lead_x_up_1_1_5  1.7320508075688774
    xi_1_1    lead_x_lo_1_1_5  -1.7320508075688774
    xi_1_1    lead_y_up_1_1_5  -0.9999999999999999
    xi_1_1    lead_y_lo_1_1_5  0.9999999999999999
    xi_1_1    lead_x_up_1_1_6  2
    xi_1_1    lead_x_lo_1_1_6  -2
    xi_1_1    lead_x_up_1_1_7  1.7320508075688776
    xi_1_1    lead_x_lo_1_1_7  -1.7320508075688776
    xi_1_1    lead_y_up_1_1_7  0.9999999999999994
    xi_1_1    lead_y_lo_1_1_7  -0.9999999999999994
    xi_1_1    lead_x_up_1_1_8  1.0000000000000009
    xi_1_1    lead_x_lo_1_1_8  -1.0000000000000009
    xi_1_1    lead_y_up_1_1_8  1.7320508075688767
    xi_1_1    lead_y_lo_1_1_8  -1.7320508075688767
    xi_1_1    lead_y_up_1_1_9  2
    xi_1_1    lead_y_lo_1_1_9  -2
    xi_1_1    lead_x_up_1_1_10  -1.0000000000000002
    xi_1_1    lead_x_lo_1_1_10  1.0000000000000002
    xi_1_1    lead_y_up_1_1_10  1.7320508075688772
    xi_1_1    lead_y_lo_1_1_10  -1.7320508075688772
    xi_1_1    lead_x_up_1_1_11  -1.7320508075688767
    xi_1_1    lead_x_lo_1_1_11  1.7320508075688767
    xi_1_1    lead_y_up_1_1_11  1.0000000000000009
    xi_1_1    lead_y_lo_1_1_11  -1.0000000000000009
    rx_1_2    dx_def_1_1  -1
    rx_1_2    dx_def_1_2  1
    rx_1_2    cone_0_1_2_0_0  -0.4999999999999998
    rx_1_2    cone_0_1_2_0_5  -0.4999999999999998
    rx_1_2    cone_0_1_2_1_5  -0.8660254037844385
    rx_1_2    cone_0_1_2_2_0  0.4999999999999999
    rx_1_2    cone_0_1_2_2_5  -1
    rx_1_2    cone_0_1_2_3_0  0.8660254037844387
    rx_1_2    cone_0_1_2_3_5  -0.8660254037844385
    rx_1_2    cone_0_1_2_4_0  1
    rx_1_2    cone_0_1_2_4_5  -0.5000000000000003
    rx_1_2    cone_0_1_2_5_0  0.8660254037844384
    rx_1_2    cone_0_1_2_6_0  0.4999999999999998
    rx_1_2    cone_0_1_2_6_4  -0.9238795325112864
    rx_1_2    cone_0_1_2_6_5  0.5000000000000002
    rx_1_2    cone_0_1_2_7_2  -0.9238795325112867
    rx_1_2    cone_0_1_2_7_3  -0.793353340291236
    rx_1_2    cone_0_1_2_7_4  -0.6087614290087191
    rx_1_2    cone_0_1_2_7_5  0.8660254037844384
    rx_1_2    cone_0_1_2_8_0  -0.4999999999999998
    rx_1_2    cone_0_1_2_8_1  -0.793353340291236
    rx_1_2    cone_0_1_2_8_2  -0.6087614290087194
    rx_1_2    cone_0_1_2_8_3  -0.3826834323650912
    rx_1_2    cone_0_1_2_8_5  1
    rx_1_2    cone_0_1_2_9_0  -0.8660254037844384
    rx_1_2    cone_0_1_2_9_1  -0.3826834323650911
    rx_1_2    cone_0_1_2_9_5  0.8660254037844389
    rx_1_2    cone_0_1_2_10_0  -1
    rx_1_2    cone_0_1_2_10_5  0.5000000000000006
    rx_1_2    cone_0_1_2_11_0  -0.8660254037844389
    rx_1_2    sweep_0_1_1_xp_2  1
    rx_1_2    sweep_0_1_1_xn_2  -1
    rx_1_2    sweep_0_1_2_xp_0  1
    rx_1_2    sweep_0_1_2_xp_1  1
    rx_1_2    sweep_0_1_2_xn_0  -1
    rx_1_2    sweep_0_1_2_xn_1  -1
    rx_1_2    target_0_2_1  1
    rx_1_2    target_0_2_3  -1
    rx_1_2    target_1_2_1  1
    rx_1_2    target_1_2_3  -1
    ry_1_2    dy_def_1_1  -1
    ry_1_2    dy_def_1_2  1
    ry_1_2    cone_0_1_2_0_0  -0.8660254037844387
    ry_1_2    cone_0_1_2_0_5  0.8660254037844387
    ry_1_2    cone_0_1_2_1_0  -1
    ry_1_2    cone_0_1_2_1_5  0.5000000000000001
    ry_1_2    cone_0_1_2_2_0  -0.8660254037844387
    ry_1_2    cone_0_1_2_3_0  -0.4999999999999998
    ry_1_2    cone_0_1_2_3_5  -0.5000000000000003
    ry_1_2    cone_0_1_2_4_5  -0.8660254037844385
    ry_1_2    cone_0_1_2_5_0  0.5000000000000004
    ry_1_2    cone_0_1_2_5_5  -1
    ry_1_2    cone_0_1_2_6_0  0.8660254037844387
    ry_1_2    cone_0_1_2_6_4  -0.3826834323650906
    ry_1_2    cone_0_1_2_6_5  -0.8660254037844386
    ry_1_2    cone_0_1_2_7_0  1
    ry_1_2    cone_0_1_2_7_2  -0.3826834323650897
    ry_1_2    cone_0_1_2_7_3  -0.6087614290087194
    ry_1_2    cone_0_1_2_7_4  -0.7933533402912364
    ry_1_2    cone_0_1_2_7_5  -0.5000000000000006
    ry_1_2    cone_0_1_2_8_0  0.8660254037844387
    ry_1_2    cone_0_1_2_8_1  -0.6087614290087197
    ry_1_2    cone_0_1_2_8_2  -0.7933533402912362
    ry_1_2    cone_0_1_2_8_3  -0.9238795325112862
    ry_1_2    cone_0_1_2_9_0  0.5000000000000006
    ry_1_2    cone_0_1_2_9_1  -0.9238795325112862
    ry_1_2    cone_0_1_2_9_5  0.4999999999999994
    ry_1_2    cone_0_1_2_10_5  0.8660254037844384
    ry_1_2    cone_0_1_2_11_0  -0.4999999999999994
    ry_1_2    cone_0_1_2_11_5  1
    ry_1_2    sweep_0_1_1_yp_2  1
    ry_1_2    sweep_0_1_1_yn_2  -1
    ry_1_2    sweep_0_1_2_yp_0  1
    ry_1_2    sweep_0_1_2_yp_1  1
    ry_1_2    sweep_0_1_2_yn_0  -1
    ry_1_2    sweep_0_1_2_yn_1  -1
    ry_1_2    target_0_2_0  -1
    ry_1_2    target_0_2_2  1
    ry_1_2    target_1_2_0  -1
    ry_1_2    target_1_2_2  1
    xi_1_2    speed_update_1_1  1
    xi_1_2    sigma_def_1_2  -4
    xi_1_2    speed_update_1_2  -1
    xi_1_2    lead_x_up_1_2_0  -2
    xi_1_2    lead_x_lo_1_2_0  2
    xi_1_2    lead_x_up_1_2_1  -1.7320508075688774
    xi_1_2    lead_x_lo_1_2_1  1.7320508075688774
    xi_1_2    lead_y_up_1_2_1  -0.9999999999999999
    xi_1_2    lead_y_lo_1_2_1  0.9999999999999999
    xi_1_2    lead_x_up_1_2_2  -1.0000000000000002
    xi_1_2    lead_x_lo_1_2_2  1.0000000000000002
    xi_1_2    lead_y_up_1_2_2  -1.7320508075688772
    xi_1_2    lead_y_lo_1_2_2  1.7320508075688772
    xi_1_2    lead_y_up_1_2_3  -2
    xi_1_2    lead_y_lo_1_2_3  2
    xi_1_2    lead_x_up_1_2_4  0.9999999999999996
    xi_1_2    lead_x_lo_1_2_4  -0.9999999999999996
    xi_1_2    lead_y_up_1_2_4  -1.7320508075688774
    xi_1_2    lead_y_lo_1_2_4  1.7320508075688774
    xi_1_2    lead_x_up_1_2_5  1.7320508075688774
    xi_1_2    lead_x_lo_1_2_5  -1.7320508075688774
    xi_1_2    lead_y_up_1_2_5  -0.9999999999999999
    xi_1_2    lead_y_lo_1_2_5  0.9999999999999999
    xi_1_2    lead_x_up_1_2_6  2
    xi_1_2    lead_x_lo_1_2_6  -2
    xi_1_2    lead_x_up_1_2_7  1.7320508075688776
    xi_1_2    lead_x_lo_1_2_7  -1.7320508075688776
    xi_1_2    lead_y_up_1_2_7  0.9999999999999994
    xi_1_2    lead_y_lo_1_2_7  -0.9999999999999994
    xi_1_2    lead_x_up_1_2_8  1.0000000000000009
    xi_1_2    lead_x_lo_1_2_8  -1.0000000000000009
    xi_1_2    lead_y_up_1_2_8  1.7320508075688767
    xi_1_2    lead_y_lo_1_2_8  -1.7320508075688767
    xi_1_2    lead_y_up_1_2_9  2
    xi_1_2    lead_y_lo_1_2_9  -2
    xi_1_2    lead_x_up_1_2_10  -1.0000000000000002
    xi_1_2    lead_x_lo_1_2_10  1.0000000000000002
    xi_1_2    lead_y_up_1_2_10  1.7320508075688772
    xi_1_2    lead_y_lo_1_2_10  -1.7320508075688772
    xi_1_2    lead_x_up_1_2_11  -1.7320508075688767
    xi_1_2    lead_x_lo_1_2_11  1.7320508075688767
    xi_1_2    lead_y_up_1_2_11  1.0000000000000009
    xi_1_2    lead_y_lo_1_2_11  -1.0000000000000009
    rx_1_3    dx_def_1_2  -1
    rx_1_3    dx_def_1_3  1
    rx_1_3    cone_0_1_3_0_0  -0.4999999999999998
    rx_1_3    cone_0_1_3_0_5  -0.4999999999999998
    rx_1_3    cone_0_1_3_1_5  -0.8660254037844385
    rx_1_3    cone_0_1_3_2_0  0.4999999999999999
    rx_1_3    cone_0_1_3_2_5  -1
    rx_1_3    cone_0_1_3_3_0  0.8660254037844387
    rx_1_3    cone_0_1_3_3_5  -0.8660254037844385
    rx_1_3    cone_0_1_3_4_0  1
    rx_1_3    cone_0_1_3_4_5  -0.5000000000000003
    rx_1_3    cone_0_1_3_5_0  0.8660254037844384
    rx_1_3    cone_0_1_3_6_0  0.4999999999999998
    rx_1_3    cone_0_1_3_6_4  -0.9238795325112864
    rx_1_3    cone_0_1_3_6_5  0.5000000000000002
    rx_1_3    cone_0_1_3_7_2  -0.9238795325112867
    rx_1_3    cone_0_1_3_7_3  -0.793353340291236
    rx_1_3    cone_0_1_3_7_4  -0.6087614290087191
    rx_1_3    cone_0_1_3_7_5  0.8660254037844384
    rx_1_3    cone_0_1_3_8_0  -0.4999999999999998
    rx_1_3    cone_0_1_3_8_1  -0.793353340291236
    rx_1_3    cone_0_1_3_8_2  -0.6087614290087194
    rx_1_3    cone_0_1_3_8_3  -0.3826834323650912
    rx_1_3    cone_0_1_3_8_5  1
    rx_1_3    cone_0_1_3_9_0  -0.8660254037844384
    rx_1_3    cone_0_1_3_9_1  -0.3826834323650911
    rx_1_3    cone_0_1_3_9_5  0.8660254037844389
    rx_1_3    cone_0_1_3_10_0  -1
    rx_1_3    cone_0_1_3_10_5  0.5000000000000006
    rx_1_3    cone_0_1_3_11_0  -0.8660254037844389
    rx_1_3    sweep_0_1_2_xp_2  1
    rx_1_3    sweep_0_1_2_xn_2  -1
    rx_1_3    sweep_0_1_3_xp_0  1
    rx_1_3    sweep_0_1_3_xp_1  1
    rx_1_3    sweep_0_1_3_xn_0  -1
    rx_1_3    sweep_0_1_3_xn_1  -1
    rx_1_3    target_0_3_1  1
    rx_1_3    target_0_3_3  -1
    rx_1_3    target_1_3_1  1
    rx_1_3    target_1_3_3  -1
    rx_1_3    target_2_3_1  1
    rx_1_3    target_2_3_3  -1
    ry_1_3    dy_def_1_2  -1
    ry_1_3    dy_def_1_3  1
    ry_1_3    cone_0_1_3_0_0  -0.8660254037844387
    ry_1_3    cone_0_1_3_0_5  0.8660254037844387
    ry_1_3    cone_0_1_3_1_0  -1
    ry_1_3    cone_0_1_3_1_5  0.5000000000000001
    ry_1_3    cone_0_1_3_2_0  -0.8660254037844387
    ry_1_3    cone_0_1_3_3_0  -0.4999999999999998
    ry_1_3    cone_0_1_3_3_5  -0.5000000000000003
    ry_1_3    cone_0_1_3_4_5  -0.8660254037844385
    ry_1_3    cone_0_1_3_5_0  0.5000000000000004
    ry_1_3    cone_0_1_3_5_5  -1
    ry_1_3    cone_0_1_3_6_0  0.8660254037844387
    ry_1_3    cone_0_1_3_6_4  -0.3826834323650906
    ry_1_3    cone_0_1_3_6_5  -0.8660254037844386
    ry_1_3    cone_0_1_3_7_0  1
    ry_1_3    cone_0_1_3_7_2  -0.3826834323650897
    ry_1_3    cone_0_1_3_7_3  -0.6087614290087194
    ry_1_3    cone_0_1_3_7_4  -0.7933533402912364
    ry_1_3    cone_0_1_3_7_5  -0.5000000000000006
    ry_1_3    cone_0_1_3_8_0  0.8660254037844387
    ry_1_3    cone_0_1_3_8_1  -0.6087614290087197
    ry_1_3    cone_0_1_3_8_2  -0.7933533402912362
    ry_1_3    cone_0_1_3_8_3  -0.9238795325112862
    ry_1_3    cone_0_1_3_9_0  0.5000000000000006
    ry_1_3    cone_0_1_3_9_1  -0.9238795325112862
    ry_1_3    cone_0_1_3_9_5  0.4999999999999994
    ry_1_3    cone_0_1_3_10_5  0.8660254037844384
    ry_1_3    cone_0_1_3_11_0  -0.4999999999999994
    ry_1_3    cone_0_1_3_11_5  1
    ry_1_3    sweep_0_1_2_yp_2  1
    ry_1_3    sweep_0_1_2_yn_2  -1
    ry_1_3    sweep_0_1_3_yp_0  1
    ry_1_3    sweep_0_1_3_yp_1  1
    ry_1_3    sweep_0_1_3_yn_0  -1
    ry_1_3    sweep_0_1_3_yn_1  -1
    ry_1_3    target_0_3_0  -1
    ry_1_3    target_0_3_2  1
    ry_1_3    target_1_3_0  -1
    ry_1_3    target_1_3_2  1
    ry_1_3    target_2_3_0  -1
    ry_1_3    target_2_3_2  1
    xi_1_3    speed_update_1_2  1
    xi_1_3    sigma_def_1_3  -4
    xi_1_3    speed_update_1_3  -1
    xi_1_3    lead_x_up_1_3_0  -2
    xi_1_3    lead_x_lo_1_3_0  2
    xi_1_3    lead_x_up_1_3_1  -1.7320508075688774
    xi_1_3    lead_x_lo_1_3_1  1.7320508075688774
    xi_1_3    lead_y_up_1_3_1  -0.9999999999999999
    xi_1_3    lead_y_lo_1_3_1  0.9999999999999999
    xi_1_3    lead_x_up_1_3_2  -1.0000000000000002
    xi_1_3    lead_x_lo_1_3_2  1.0000000000000002
    xi_1_3    lead_y_up_1_3_2  -1.7320508075688772
    xi_1_3    lead_y_lo_1_3_2  1.7320508075688772
    xi_1_3    lead_y_up_1_3_3  -2
    xi_1_3    lead_y_lo_1_3_3  2
    xi_1_3    lead_x_up_1_3_4  0.9999999999999996
    xi_1_3    lead_x_lo_1_3_4  -0.9999999999999996
    xi_1_3    lead_y_up_1_3_4  -1.7320508075688774
    xi_1_3    lead_y_lo_1_3_4  1.7320508075688774
    xi_1_3    lead_x_up_1_3_5  1.7320508075688774
    xi_1_3    lead_x_lo_1_3_5  -1.7320508075688774
    xi_1_3    lead_y_up_1_3_5  -0.9999999999999999
    xi_1_3    lead_y_lo_1_3_5  0.9999999999999999
    xi_1_3    lead_x_up_1_3_6  2
    xi_1_3    lead_x_lo_1_3_6  -2
    xi_1_3    lead_x_up_1_3_7  1.7320508075688776
    xi_1_3    lead_x_lo_1_3_7  -1.7320508075688776
    xi_1_3    lead_y_up_1_3_7  0.9999999999999994
    xi_1_3    lead_y_lo_1_3_7  -0.9999999999999994
    xi_1_3    lead_x_up_1_3_8  1.0000000000000009
    xi_1_3    lead_x_lo_1_3_8  -1.0000000000000009
    xi_1_3    lead_y_up_1_3_8  1.7320508075688767
    xi_1_3    lead_y_lo_1_3_8  -1.7320508075688767
    xi_1_3    lead_y_up_1_3_9  2
    xi_1_3    lead_y_lo_1_3_9  -2
    xi_1_3    lead_x_up_1_3_10  -1.0000000000000002
    xi_1_3    lead_x_lo_1_3_10  1.0000000000000002
    xi_1_3    lead_y_up_1_3_10  1.7320508075688772
    xi_1_3    lead_y_lo_1_3_10  -1.7320508075688772
    xi_1_3    lead_x_up_1_3_11  -1.7320508075688767
    xi_1_3    lead_x_lo_1_3_11  1.7320508075688767
    xi_1_3    lead_y_up_1_3_11  1.0000000000000009
    xi_1_3    lead_y_lo_1_3_11  -1.0000000000000009
    rx_1_4    dx_def_1_3  -1
    rx_1_4    dx_def_1_4  1
    rx_1_4    cone_0_1_4_0_0  -0.4999999999999998
    rx_1_4    cone_0_1_4_0_5  -0.4999999999999998
    rx_1_4    cone_0_1_4_1_5  -0.8660254037844385
    rx_1_4    cone_0_1_4_2_0  0.4999999999999999
    rx_1_4    cone_0_1_4_2_5  -1
    rx_1_4    cone_0_1_4_3_0  0.8660254037844387
    rx_1_4    cone_0_1_4_3_5  -0.8660254037844385
    rx_1_4    cone_0_1_4_4_0  1
    rx_1_4    cone_0_1_4_4_5  -0.5000000000000003
    rx_1_4    cone_0_1_4_5_0  0.8660254037844384
    rx_1_4    cone_0_1_4_6_0  0.4999999999999998
    rx_1_4    cone_0_1_4_6_4  -0.9238795325112864
    rx_1_4    cone_0_1_4_6_5  0.5000000000000002
    rx_1_4    cone_0_1_4_7_2  -0.9238795325112867
    rx_1_4    cone_0_1_4_7_3  -0.793353340291236
    rx_1_4    cone_0_1_4_7_4  -0.6087614290087191
    rx_1_4    cone_0_1_4_7_5  0.8660254037844384
    rx_1_4    cone_0_1_4_8_0  -0.4999999999999998
    rx_1_4    cone_0_1_4_8_1  -0.793353340291236
    rx_1_4    cone_0_1_4_8_2  -0.6087614290087194
    rx_1_4    cone_0_1_4_8_3  -0.3826834323650912
    rx_1_4    cone_0_1_4_8_5  1
    rx_1_4    cone_0_1_4_9_0  -0.8660254037844384
    rx_1_4    cone_0_1_4_9_1  -0.3826834323650911
    rx_1_4    cone_0_1_4_9_5  0.8660254037844389
    rx_1_4    cone_0_1_4_10_0  -1
    rx_1_4    cone_0_1_4_10_5  0.5000000000000006
    rx_1_4    cone_0_1_4_11_0  -0.8660254037844389
    rx_1_4    sweep_0_1_3_xp_2  1
    rx_1_4    sweep_0_1_3_xn_2  -1
    rx_1_4    sweep_0_1_4_xp_0  1
    rx_1_4    sweep_0_1_4_xp_1  1
    rx_1_4    sweep_0_1_4_xn_0  -1
    rx_1_4    sweep_0_1_4_xn_1  -1
    rx_1_4    target_0_4_1  1
    rx_1_4    target_0_4_3  -1
    rx_1_4    target_1_4_1  1
    rx_1_4    target_1_4_3  -1
    rx_1_4    target_2_4_1  1
    rx_1_4    target_2_4_3  -1
    ry_1_4    dy_def_1_3  -1
    ry_1_4    dy_def_1_4  1
    ry_1_4    cone_0_1_4_0_0  -0.8660254037844387
    ry_1_4    cone_0_1_4_0_5  0.8660254037844387
    ry_1_4    cone_0_1_4_1_0  -1
    ry_1_4    cone_0_1_4_1_5  0.5000000000000001
    ry_1_4    cone_0_1_4_2_0  -0.8660254037844387
    ry_1_4    cone_0_1_4_3_0  -0.4999999999999998
    ry_1_4    cone_0_1_4_3_5  -0.5000000000000003
    ry_1_4    cone_0_1_4_4_5  -0.8660254037844385
    ry_1_4    cone_0_1_4_5_0  0.5000000000000004
    ry_1_4    cone_0_1_4_5_5  -1
    ry_1_4    cone_0_1_4_6_0  0.8660254037844387
    ry_1_4    cone_0_1_4_6_4  -0.3826834323650906
    ry_1_4    cone_0_1_4_6_5  -0.8660254037844386
    ry_1_4    cone_0_1_4_7_0  1
    ry_1_4    cone_0_1_4_7_2  -0.3826834323650897
    ry_1_4    cone_0_1_4_7_3  -0.6087614290087194
    ry_1_4    cone_0_1_4_7_4  -0.7933533402912364
    ry_1_4    cone_0_1_4_7_5  -0.5000000000000006
    ry_1_4    cone_0_1_4_8_0  0.8660254037844387
    ry_1_4    cone_0_1_4_8_1  -0.6087614290087197
    ry_1_4    cone_0_1_4_8_2  -0.7933533402912362
    ry_1_4    cone_0_1_4_8_3  -0.9238795325112862
    ry_1_4    cone_0_1_4_9_0  0.5000000000000006
    ry_1_4    cone_0_1_4_9_1  -0.9238795325112862
    ry_1_4    cone_0_1_4_9_5  0.4999999999999994
    ry_1_4    cone_0_1_4_10_5  0.8660254037844384
    ry_1_4    cone_0_1_4_11_0  -0.4999999999999994
    ry_1_4    cone_0_1_4_11_5  1
    ry_1_4    sweep_0_1_3_yp_2  1
    ry_1_4    sweep_0_1_3_yn_2  -1
    ry_1_4    sweep_0_1_4_yp_0  1
    ry_1_4    sweep_0_1_4_yp_1  1
    ry_1_4    sweep_0_1_4_yn_0  -1
    ry_1_4    sweep_0_1_4_yn_1  -1
    ry_1_4    target_0_4_0  -1
    ry_1_4    target_0_4_2  1
    ry_1_4    target_1_4_0  -1
    ry_1_4    target_1_4_2  1
    ry_1_4    target_2_4_0  -1
    ry_1_4    target_2_4_2  1
    xi_1_4    speed_update_1_3  1
    xi_1_4    sigma_def_1_4  -4
    xi_1_4    speed_update_1_4  -1
    xi_1_4    lead_x_up_1_4_0  -2
    xi_1_4    lead_x_lo_1_4_0  2
    xi_1_4    lead_x_up_1_4_1  -1.7320508075688774
    xi_1_4    lead_x_lo_1_4_1  1.7320508075688774
    xi_1_4    lead_y_up_1_4_1  -0.9999999999999999
    xi_1_4    lead_y_lo_1_4_1  0.9999999999999999
    xi_1_4    lead_x_up_1_4_2  -1.0000000000000002
    xi_1_4    lead_x_lo_1_4_2  1.0000000000000002
    xi_1_4    lead_y_up_1_4_2  -1.7320508075688772
    xi_1_4    lead_y_lo_1_4_2  1.7320508075688772
    xi_1_4    lead_y_up_1_4_3  -2
    xi_1_4    lead_y_lo_1_4_3  2
    xi_1_4    lead_x_up_1_4_4  0.9999999999999996
    xi_1_4    lead_x_lo_1_4_4  -0.9999999999999996
    xi_1_4    lead_y_up_1_4_4  -1.7320508075688774
    xi_1_4    lead_y_lo_1_4_4  1.7320508075688774
    xi_1_4    lead_x_up_1_4_5  1.7320508075688774
    xi_1_4    lead_x_lo_1_4_5  -1.7320508075688774
    xi_1_4    lead_y_up_1_4_5  -0.9999999999999999
    xi_1_4    lead_y_lo_1_4_5  0.9999999999999999
    xi_1_4    lead_x_up_1_4_6  2
    xi_1_4    lead_x_lo_1_4_6  -2
    xi_1_4    lead_x_up_1_4_7  1.7320508075688776
    xi_1_4    lead_x_lo_1_4_7  -1.7320508075688776
    xi_1_4    lead_y_up_1_4_7  0.9999999999999994
    xi_1_4    lead_y_lo_1_4_7  -0.9999999999999994
    xi_1_4    lead_x_up_1_4_8  1.0000000000000009
    xi_1_4    lead_x_lo_1_4_8  -1.0000000000000009
    xi_1_4    lead_y_up_1_4_8  1.7320508075688767
    xi_1_4    lead_y_lo_1_4_8  -1.7320508075688767
    xi_1_4    lead_y_up_1_4_9  2
    xi_1_4    lead_y_lo_1_4_9  -2
    xi_1_4    lead_x_up_1_4_10  -1.0000000000000002
    xi_1_4    lead_x_lo_1_4_10  1.0000000000000002
    xi_1_4    lead_y_up_1_4_10  1.7320508075688772
    xi_1_4    lead_y_lo_1_4_10  -1.7320508075688772
    xi_1_4    lead_x_up_1_4_11  -1.7320508075688767
    xi_1_4    lead_x_lo_1_4_11  1.7320508075688767
    xi_1_4    lead_y_up_1_4_11  1.0000000000000009
    xi_1_4    lead_y_lo_1_4_11  -1.0000000000000009
    rx_1_5    dx_def_1_4  -1
    rx_1_5    dx_def_1_5  1
    rx_1_5    cone_0_1_5_0_0  -0.4999999999999998
    rx_1_5    cone_0_1_5_0_5  -0.4999999999999998
    rx_1_5    cone_0_1_5_1_5  -0.8660254037844385
    rx_1_5    cone_0_1_5_2_0  0.4999999999999999
    rx_1_5    cone_0_1_5_2_5  -1
    rx_1_5    cone_0_1_5_3_0  0.8660254037844387
    rx_1_5    cone_0_1_5_3_5  -0.8660254037844385
    rx_1_5    cone_0_1_5_4_0  1
    rx_1_5    cone_0_1_5_4_5  -0.5000000000000003
    rx_1_5    cone_0_1_5_5_0  0.8660254037844384
    rx_1_5    cone_0_1_5_6_0  0.4999999999999998
    rx_1_5    cone_0_1_5_6_4  -0.9238795325112864
    rx_1_5    cone_0_1_5_6_5  0.5000000000000002
    rx_1_5    cone_0_1_5_7_2  -0.9238795325112867
    rx_1_5    cone_0_1_5_7_3  -0.793353340291236
    rx_1_5    cone_0_1_5_7_4  -0.6087614290087191
    rx_1_5    cone_0_1_5_7_5  0.8660254037844384
    rx_1_5    cone_0_1_5_8_0  -0.4999999999999998
    rx_1_5    cone_0_1_5_8_1  -0.793353340291236
    rx_1_5    cone_0_1_5_8_2  -0.6087614290087194
    rx_1_5    cone_0_1_5_8_3  -0.3826834323650912
    rx_1_5    cone_0_1_5_8_5  1
    rx_1_5    cone_0_1_5_9_0  -0.8660254037844384
    rx_1_5    cone_0_1_5_9_1  -0.3826834323650911
    rx_1_5    cone_0_1_5_9_5  0.8660254037844389
    rx_1_5    cone_0_1_5_10_0  -1
    rx_1_5    cone_0_1_5_10_5  0.5000000000000006
    rx_1_5    cone_0_1_5_11_0  -0.8660254037844389
    rx_1_5    sweep_0_1_4_xp_2  1
    rx_1_5    sweep_0_1_4_xn_2  -1
    rx_1_5    sweep_0_1_5_xp_0  1
    rx_1_5    sweep_0_1_5_xp_1  1
    rx_1_5    sweep_0_1_5_xn_0  -1
    rx_1_5    sweep_0_1_5_xn_1  -1
    rx_1_5    target_0_5_1  1
    rx_1_5    target_0_5_3  -1
    rx_1_5    target_1_5_1  1
    rx_1_5    target_1_5_3  -1
    rx_1_5    target_2_5_1  1
    rx_1_5    target_2_5_3  -1
    ry_1_5    dy_def_1_4  -1
    ry_1_5    dy_def_1_5  1
    ry_1_5    cone_0_1_5_0_0  -0.8660254037844387
    ry_1_5    cone_0_1_5_0_5  0.8660254037844387
    ry_1_5    cone_0_1_5_1_0  -1
    ry_1_5    cone_0_1_5_1_5  0.5000000000000001
    ry_1_5    cone_0_1_5_2_0  -0.8660254037844387
    ry_1_5    cone_0_1_5_3_0  -0.4999999999999998
    ry_1_5    cone_0_1_5_3_5  -0.5000000000000003
    ry_1_5    cone_0_1_5_4_5  -0.8660254037844385
    ry_1_5    cone_0_1_5_5_0  0.5000000000000004
    ry_1_5    cone_0_1_5_5_5  -1
    ry_1_5    cone_0_1_5_6_0  0.8660254037844387
    ry_1_5    cone_0_1_5_6_4  -0.3826834323650906
    ry_1_5    cone_0_1_5_6_5  -0.8660254037844386
    ry_1_5    cone_0_1_5_7_0  1
    ry_1_5    cone_0_1_5_7_2  -0.3826834323650897
    ry_1_5    cone_0_1_5_7_3  -0.6087614290087194
    ry_1_5    cone_0_1_5_7_4  -0.7933533402912364
    ry_1_5    cone_0_1_5_7_5  -0.5000000000000006
    ry_1_5    cone_0_1_5_8_0  0.8660254037844387
    ry_1_5    cone_0_1_5_8_1  -0.6087614290087197
    ry_1_5    cone_0_1_5_8_2  -0.7933533402912362
    ry_1_5    cone_0_1_5_8_3  -0.9238795325112862
    ry_1_5    cone_0_1_5_9_0  0.5000000000000006
    ry_1_5    cone_0_1_5_9_1  -0.9238795325112862
    ry_1_5    cone_0_1_5_9_5  0.4999999999999994
    ry_1_5    cone_0_1_5_10_5  0.8660254037844384
    ry_1_5    cone_0_1_5_11_0  -0.4999999999999994
    ry_1_5    cone_0_1_5_11_5  1
    ry_1_5    sweep_0_1_4_yp_2  1
    ry_1_5    sweep_0_1_4_yn_2  -1
    ry_1_5    sweep_0_1_5_yp_0  1
    ry_1_5    sweep_0_1_5_yp_1  1
    ry_1_5    sweep_0_1_5_yn_0  -1
    ry_1_5    sweep_0_1_5_yn_1  -1
    ry_1_5    target_0_5_0  -1
    ry_1_5    target_0_5_2  1
    ry_1_5    target_1_5_0  -1
    ry_1_5    target_1_5_2  1
    ry_1_5    target_2_5_0  -1
    ry_1_5    target_2_5_2  1
    xi_1_5    speed_update_1_4  1
    xi_1_5    sigma_def_1_5  -4
    xi_1_5    speed_update_1_5  -1
    xi_1_5    lead_x_up_1_5_0  -2
    xi_1_5    lead_x_lo_1_5_0  2
    xi_1_5    lead_x_up_1_5_1  -1.7320508075688774
    xi_1_5    lead_x_lo_1_5_1  1.7320508075688774
    xi_1_5    lead_y_up_1_5_1  -0.9999999999999999
    xi_1_5    lead_y_lo_1_5_1  0.9999999999999999
    xi_1_5    lead_x_up_1_5_2  -1.0000000000000002
    xi_1_5    lead_x_lo_1_5_2  1.0000000000000002
    xi_1_5    lead_y_up_1_5_2  -1.7320508075688772
    xi_1_5    lead_y_lo_1_5_2  1.7320508075688772
    xi_1_5    lead_y_up_1_5_3  -2
    xi_1_5    lead_y_lo_1_5_3  2
    xi_1_5    lead_x_up_1_5_4  0.9999999999999996
    xi_1_5    lead_x_lo_1_5_4  -0.9999999999999996
    xi_1_5    lead_y_up_1_5_4  -1.7320508075688774
    xi_1_5    lead_y_lo_1_5_4  1.7320508075688774
    xi_1_5    lead_x_up_1_5_5  1.7320508075688774
    xi_1_5    lead_x_lo_1_5_5  -1.7320508075688774
    xi_1_5    lead_y_up_1_5_5  -0.9999999999999999
    xi_1_5    lead_y_lo_1_5_5  0.9999999999999999
    xi_1_5    lead_x_up_1_5_6  2
    xi_1_5    lead_x_lo_1_5_6  -2
    xi_1_5    lead_x_up_1_5_7  1.7320508075688776
    xi_1_5    lead_x_lo_1_5_7  -1.7320508075688776
    xi_1_5    lead_y_up_1_5_7  0.9999999999999994
    xi_1_5    lead_y_lo_1_5_7  -0.9999999999999994
    xi_1_5    lead_x_up_1_5_8  1.0000000000000009
    xi_1_5    lead_x_lo_1_5_8  -1.0000000000000009
    xi_1_5    lead_y_up_1_5_8  1.7320508075688767
    xi_1_5    lead_y_lo_1_5_8  -1.7320508075688767
    xi_1_5    lead_y_up_1_5_9  2
    xi_1_5    lead_y_lo_1_5_9  -2
    xi_1_5    lead_x_up_1_5_10  -1.0000000000000002
    xi_1_5    lead_x_lo_1_5_10  1.0000000000000002
    xi_1_5    lead_y_up_1_5_10  1.7320508075688772
    xi_1_5    lead_y_lo_1_5_10  -1.7320508075688772
    xi_1_5    lead_x_up_1_5_11  -1.7320508075688767
    xi_1_5    lead_x_lo_1_5_11  1.7320508075688767
    xi_1_5    lead_y_up_1_5_11  1.0000000000000009
    xi_1_5    lead_y_lo_1_5_11  -1.0000000000000009
    rx_1_6    dx_def_1_5  -1
    rx_1_6    dx_def_1_6  1
    rx_1_6    cone_0_1_6_0_0  -0.4999999999999998
    rx_1_6    cone_0_1_6_0_5  -0.4999999999999998
    rx_1_6    cone_0_1_6_1_5  -0.8660254037844385
    rx_1_6    cone_0_1_6_2_0  0.4999999999999999
    rx_1_6    cone_0_1_6_2_5  -1
    rx_1_6    cone_0_1_6_3_0  0.8660254037844387
    rx_1_6    cone_0_1_6_3_5  -0.8660254037844385
    rx_1_6    cone_0_1_6_4_0  1
    rx_1_6    cone_0_1_6_4_5  -0.5000000000000003
    rx_1_6    cone_0_1_6_5_0  0.8660254037844384
    rx_1_6    cone_0_1_6_6_0  0.4999999999999998
    rx_1_6    cone_0_1_6_6_4  -0.9238795325112864
    rx_1_6    cone_0_1_6_6_5  0.5000000000000002
    rx_1_6    cone_0_1_6_7_2  -0.9238795325112867
    rx_1_6    cone_0_1_6_7_3  -0.793353340291236
    rx_1_6    cone_0_1_6_7_4  -0.6087614290087191
    rx_1_6    cone_0_1_6_7_5  0.8660254037844384
    rx_1_6    cone_0_1_6_8_0  -0.4999999999999998
    rx_1_6    cone_0_1_6_8_1  -0.793353340291236
    rx_1_6    cone_0_1_6_8_2  -0.6087614290087194
    rx_1_6    cone_0_1_6_8_3  -0.3826834323650912
    rx_1_6    cone_0_1_6_8_5  1
    rx_1_6    cone_0_1_6_9_0  -0.8660254037844384
    rx_1_6    cone_0_1_6_9_1  -0.3826834323650911
    rx_1_6    cone_0_1_6_9_5  0.8660254037844389
    rx_1_6    cone_0_1_6_10_0  -1
    rx_1_6    cone_0_1_6_10_5  0.5000000000000006
    rx_1_6    cone_0_1_6_11_0  -0.8660254037844389
    rx_1_6    sweep_0_1_5_xp_2  1
    rx_1_6    sweep_0_1_5_xn_2  -1
    rx_1_6    sweep_0_1_6_xp_0  1
    rx_1_6    sweep_0_1_6_xp_1  1
    rx_1_6    sweep_0_1_6_xn_0  -1
    rx_1_6    sweep_0_1_6_xn_1  -1
    rx_1_6    target_0_6_1  1
    rx_1_6    target_0_6_3  -1
    rx_1_6    target_1_6_1  1
    rx_1_6    target_1_6_3  -1
    rx_1_6    target_2_6_1  1
    rx_1_6    target_2_6_3  -1
    ry_1_6    dy_def_1_5  -1
    ry_1_6    dy_def_1_6  1
    ry_1_6    cone_0_1_6_0_0  -0.8660254037844387
    ry_1_6    cone_0_1_6_0_5  0.8660254037844387
    ry_1_6    cone_0_1_6_1_0  -1
    ry_1_6    cone_0_1_6_1_5  0.5000000000000001
    ry_1_6    cone_0_1_6_2_0  -0.8660254037844387
    ry_1_6    cone_0_1_6_3_0  -0.4999999999999998
    ry_1_6    cone_0_1_6_3_5  -0.5000000000000003
    ry_1_6    cone_0_1_6_4_5  -0.8660254037844385
    ry_1_6    cone_0_1_6_5_0  0.5000000000000004
    ry_1_6    cone_0_1_6_5_5  -1
    ry_1_6    cone_0_1_6_6_0  0.8660254037844387
    ry_1_6    cone_0_1_6_6_4  -0.3826834323650906
    ry_1_6    cone_0_1_6_6_5  -0.8660254037844386
    ry_1_6    cone_0_1_6_7_0  1
    ry_1_6    cone_0_1_6_7_2  -0.3826834323650897
    ry_1_6    cone_0_1_6_7_3  -0.6087614290087194
    ry_1_6    cone_0_1_6_7_4  -0.7933533402912364
    ry_1_6    cone_0_1_6_7_5  -0.5000000000000006
    ry_1_6    cone_0_1_6_8_0  0.8660254037844387
    ry_1_6    cone_0_1_6_8_1  -0.6087614290087197
    ry_1_6    cone_0_1_6_8_2  -0.7933533402912362
    ry_1_6    cone_0_1_6_8_3  -0.9238795325112862
    ry_1_6    cone_0_1_6_9_0  0.5000000000000006
    ry_1_6    cone_0_1_6_9_1  -0.9238795325112862
    ry_1_6    cone_0_1_6_9_5  0.4999999999999994
    ry_1_6    cone_0_1_6_10_5  0.8660254037844384
    ry_1_6    cone_0_1_6_11_0  -0.4999999999999994
    ry_1_6    cone_0_1_6_11_5  1
    ry_1_6    sweep_0_1_5_yp_2  1
    ry_1_6    sweep_0_1_5_yn_2  -1
    ry_1_6    sweep_0_1_6_yp_0  1
    ry_1_6    sweep_0_1_6_yp_1  1
    ry_1_6    sweep_0_1_6_yn_0  -1
    ry_1_6    sweep_0_1_6_yn_1  -1
    ry_1_6    target_0_6_0  -1
    ry_1_6    target_0_6_2  1
    ry_1_6    target_1_6_0  -1
    ry_1_6    target_1_6_2  1
    ry_1_6    target_2_6_0  -1
    ry_1_6    target_2_6_2  1
    xi_1_6    speed_update_1_5  1
    xi_1_6    sigma_def_1_6  -4
    xi_1_6    speed_update_1_6  -1
    xi_1_6    lead_x_up_1_6_0  -2
    xi_1_6    lead_x_lo_1_6_0  2
    xi_1_6    lead_x_up_1_6_1  -1.7320508075688774
    xi_1_6    lead_x_lo_1_6_1  1.7320508075688774
    xi_1_6    lead_y_up_1_6_1  -0.9999999999999999
    xi_1_6    lead_y_lo_1_6_1  0.9999999999999999
    xi_1_6    lead_x_up_1_6_2  -1.0000000000000002
    xi_1_6    lead_x_lo_1_6_2  1.0000000000000002
    xi_1_6    lead_y_up_1_6_2  -1.7320508075688772
    xi_1_6    lead_y_lo_1_6_2  1.7320508075688772
    xi_1_6    lead_y_up_1_6_3  -2
    xi_1_6    lead_y_lo_1_6_3  2
    xi_1_6    lead_x_up_1_6_4  0.9999999999999996
    xi_1_6    lead_x_lo_1_6_4  -0.9999999999999996
    xi_1_6    lead_y_up_1_6_4  -1.7320508075688774
    xi_1_6    lead_y_lo_1_6_4  1.7320508075688774
    xi_1_6    lead_x_up_1_6_5  1.7320508075688774
    xi_1_6    lead_x_lo_1_6_5  -1.7320508075688774
    xi_1_6    lead_y_up_1_6_5  -0.9999999999999999
    xi_1_6    lead_y_lo_1_6_5  0.9999999999999999
    xi_1_6    lead_x_up_1_6_6  2
    xi_1_6    lead_x_lo_1_6_6  -2
    xi_1_6    lead_x_up_1_6_7  1.7320508075688776
    xi_1_6    lead_x_lo_1_6_7  -1.7320508075688776
    xi_1_6    lead_y_up_1_6_7  0.9999999999999994
    xi_1_6    lead_y_lo_1_6_7  -0.9999999999999994
    xi_1_6    lead_x_up_1_6_8  1.0000000000000009
    xi_1_6    lead_x_lo_1_6_8  -1.0000000000000009
    xi_1_6    lead_y_up_1_6_8  1.7320508075688767
    xi_1_6    lead_y_lo_1_6_8  -1.7320508075688767
    xi_1_6    lead_y_up_1_6_9  2
    xi_1_6    lead_y_lo_1_6_9  -2
    xi_1_6    lead_x_up_1_6_10  -1.0000000000000002
    xi_1_6    lead_x_lo_1_6_10  1.0000000000000002
    xi_1_6    lead_y_up_1_6_10  1.7320508075688772
    xi_1_6    lead_y_lo_1_6_10  -1.7320508075688772
    xi_1_6    lead_x_up_1_6_11  -1.7320508075688767
    xi_1_6    lead_x_lo_1_6_11  1.7320508075688767
    xi_1_6    lead_y_up_1_6_11  1.0000000000000009
    xi_1_6    lead_y_lo_1_6_11  -1.0000000000000009
    rx_1_7    dx_def_1_6  -1
    rx_1_7    dx_def_1_7  1
    rx_1_7    cone_0_1_7_0_0  -0.4999999999999998
    rx_1_7    cone_0_1_7_0_5  -0.4999999999999998
    rx_1_7    cone_0_1_7_1_5  -0.8660254037844385
    rx_1_7    cone_0_1_7_2_0  0.4999999999999999
    rx_1_7    cone_0_1_7_2_5  -1
    rx_1_7    cone_0_1_7_3_0  0.8660254037844387
    rx_1_7    cone_0_1_7_3_5  -0.8660254037844385
    rx_1_7    cone_0_1_7_4_0  1
    rx_1_7    cone_0_1_7_4_5  -0.5000000000000003
    rx_1_7    cone_0_1_7_5_0  0.8660254037844384
    rx_1_7    cone_0_1_7_6_0  0.4999999999999998
    rx_1_7    cone_0_1_7_6_4  -0.9238795325112864
    rx_1_7    cone_0_1_7_6_5  0.5000000000000002
    rx_1_7    cone_0_1_7_7_2  -0.9238795325112867
    rx_1_7    cone_0_1_7_7_3  -0.793353340291236
    rx_1_7    cone_0_1_7_7_4  -0.6087614290087191
    rx_1_7    cone_0_1_7_7_5  0.8660254037844384
    rx_1_7    cone_0_1_7_8_0  -0.4999999999999998
    rx_1_7    cone_0_1_7_8_1  -0.793353340291236
    rx_1_7    cone_0_1_7_8_2  -0.6087614290087194
    rx_1_7    cone_0_1_7_8_3  -0.3826834323650912
    rx_1_7    cone_0_1_7_8_5  1
    rx_1_7    cone_0_1_7_9_0  -0.8660254037844384
    rx_1_7    cone_0_1_7_9_1  -0.3826834323650911
    rx_1_7    cone_0_1_7_9_5  0.8660254037844389
    rx_1_7    cone_0_1_7_10_0  -1
    rx_1_7    cone_0_1_7_10_5  0.5000000000000006
    rx_1_7    cone_0_1_7_11_0  -0.8660254037844389
    rx_1_7    sweep_0_1_6_xp_2  1
    rx_1_7    sweep_0_1_6_xn_2  -1
    rx_1_7    sweep_0_1_7_xp_0  1
    rx_1_7    sweep_0_1_7_xp_1  1
    rx_1_7    sweep_0_1_7_xn_0  -1
    rx_1_7    sweep_0_1_7_xn_1  -1
    rx_1_7    target_0_7_1  1
    rx_1_7    target_0_7_3  -1
    rx_1_7    target_1_7_1  1
    rx_1_7    target_1_7_3  -1
    rx_1_7    target_2_7_1  1
    rx_1_7    target_2_7_3  -1
    ry_1_7    dy_def_1_6  -1
    ry_1_7    dy_def_1_7  1
    ry_1_7    cone_0_1_7_0_0  -0.8660254037844387
    ry_1_7    cone_0_1_7_0_5  0.8660254037844387
    ry_1_7    cone_0_1_7_1_0  -1
    ry_1_7    cone_0_1_7_1_5  0.5000000000000001
    ry_1_7    cone_0_1_7_2_0  -0.8660254037844387
    ry_1_7    cone_0_1_7_3_0  -0.4999999999999998
    ry_1_7    cone_0_1_7_3_5  -0.5000000000000003
    ry_1_7    cone_0_1_7_4_5  -0.8660254037844385
    ry_1_7    cone_0_1_7_5_0  0.5000000000000004
    ry_1_7    cone_0_1_7_5_5  -1
    ry_1_7    cone_0_1_7_6_0  0.8660254037844387
    ry_1_7    cone_0_1_7_6_4  -0.3826834323650906
    ry_1_7    cone_0_1_7_6_5  -0.8660254037844386
    ry_1_7    cone_0_1_7_7_0  1
    ry_1_7    cone_0_1_7_7_2  -0.3826834323650897
    ry_1_7    cone_0_1_7_7_3  -0.6087614290087194
    ry_1_7    cone_0_1_7_7_4  -0.7933533402912364
    ry_1_7    cone_0_1_7_7_5  -0.5000000000000006
    ry_1_7    cone_0_1_7_8_0  0.8660254037844387
    ry_1_7    cone_0_1_7_8_1  -0.6087614290087197
    ry_1_7    cone_0_1_7_8_2  -0.7933533402912362
    ry_1_7    cone_0_1_7_8_3  -0.9238795325112862
    ry_1_7    cone_0_1_7_9_0  0.5000000000000006
    ry_1_7    cone_0_1_7_9_1  -0.9238795325112862
    ry_1_7    cone_0_1_7_9_5  0.4999999999999994
    ry_1_7    cone_0_1_7_10_5  0.8660254037844384
    ry_1_7    cone_0_1_7_11_0  -0.4999999999999994
    ry_1_7    cone_0_1_7_11_5  1
    ry_1_7    sweep_0_1_6_yp_2  1
    ry_1_7    sweep_0_1_6_yn_2  -1
    ry_1_7    sweep_0_1_7_yp_0  1
    ry_1_7    sweep_0_1_7_yp_1  1
    ry_1_7    sweep_0_1_7_yn_0  -1
    ry_1_7    sweep_0_1_7_yn_1  -1
    ry_1_7    target_0_7_0  -1
    ry_1_7    target_0_7_2  1
    ry_1_7    target_1_7_0  -1
    ry_1_7    target_1_7_2  1
    ry_1_7    target_2_7_0  -1
    ry_1_7    target_2_7_2  1
    xi_1_7    speed_update_1_6  1
    xi_1_7    sigma_def_1_7  -4
    xi_1_7    speed_update_1_7  -1
    xi_1_7    lead_x_up_1_7_0  -2
    xi_1_7    lead_x_lo_1_7_0  2
    xi_1_7    lead_x_up_1_7_1  -1.7320508075688774
    xi_1_7    lead_x_lo_1_7_1  1.7320508075688774
    xi_1_7    lead_y_up_1_7_1  -0.9999999999999999
    xi_1_7    lead_y_lo_1_7_1  0.9999999999999999
    xi_1_7    lead_x_up_1_7_2  -1.0000000000000002
    xi_1_7    lead_x_lo_1_7_2  1.0000000000000002
    xi_1_7    lead_y_up_1_7_2  -1.7320508075688772
    xi_1_7    lead_y_lo_1_7_2  1.7320508075688772
    xi_1_7    lead_y_up_1_7_3  -2
    xi_1_7    lead_y_lo_1_7_3  2
    xi_1_7    lead_x_up_1_7_4  0.9999999999999996
    xi_1_7    lead_x_lo_1_7_4  -0.9999999999999996
    xi_1_7    lead_y_up_1_7_4  -1.7320508075688774
    xi_1_7    lead_y_lo_1_7_4  1.7320508075688774
    xi_1_7    lead_x_up_1_7_5  1.7320508075688774
    xi_1_7    lead_x_lo_1_7_5  -1.7320508075688774
    xi_1_7    lead_y_up_1_7_5  -0.9999999999999999
    xi_1_7    lead_y_lo_1_7_5  0.9999999999999999
    xi_1_7    lead_x_up_1_7_6  2
    xi_1_7    lead_x_lo_1_7_6  -2
    xi_1_7    lead_x_up_1_7_7  1.7320508075688776
    xi_1_7    lead_x_lo_1_7_7  -1.7320508075688776
    xi_1_7    lead_y_up_1_7_7  0.9999999999999994
    xi_1_7    lead_y_lo_1_7_7  -0.9999999999999994
    xi_1_7    lead_x_up_1_7_8  1.0000000000000009
    xi_1_7    lead_x_lo_1_7_8  -1.0000000000000009
    xi_1_7    lead_y_up_1_7_8  1.7320508075688767
    xi_1_7    lead_y_lo_1_7_8  -1.7320508075688767
    xi_1_7    lead_y_up_1_7_9  2
    xi_1_7    lead_y_lo_1_7_9  -2
    xi_1_7    lead_x_up_1_7_10  -1.0000000000000002
    xi_1_7    lead_x_lo_1_7_10  1.0000000000000002
    xi_1_7    lead_y_up_1_7_10  1.7320508075688772
    xi_1_7    lead_y_lo_1_7_10  -1.7320508075688772
    xi_1_7    lead_x_up_1_7_11  -1.7320508075688767
    xi_1_7    lead_x_lo_1_7_11  1.7320508075688767
    xi_1_7    lead_y_up_1_7_11  1.0000000000000009
    xi_1_7    lead_y_lo_1_7_11  -1.0000000000000009
    rx_1_8    dx_def_1_7  -1
    rx_1_8    dx_def_1_8  1
    rx_1_8    cone_0_1_8_0_0  -0.4999999999999998
    rx_1_8    cone_0_1_8_0_5  -0.4999999999999998
    rx_1_8    cone_0_1_8_1_5  -0.8660254037844385
    rx_1_8    cone_0_1_8_2_0  0.4999999999999999
    rx_1_8    cone_0_1_8_2_5  -1
    rx_1_8    cone_0_1_8_3_0  0.8660254037844387
    rx_1_8    cone_0_1_8_3_5  -0.8660254037844385
    rx_1_8    cone_0_1_8_4_0  1
    rx_1_8    cone_0_1_8_4_5  -0.5000000000000003
    rx_1_8    cone_0_1_8_5_0  0.8660254037844384
    rx_1_8    cone_0_1_8_6_0  0.4999999999999998
    rx_1_8    cone_0_1_8_6_4  -0.9238795325112864
    rx_1_8    cone_0_1_8_6_5  0.5000000000000002
    rx_1_8    cone_0_1_8_7_2  -0.9238795325112867
    rx_1_8    cone_0_1_8_7_3  -0.793353340291236
    rx_1_8    cone_0_1_8_7_4  -0.6087614290087191
    rx_1_8    cone_0_1_8_7_5  0.8660254037844384
    rx_1_8    cone_0_1_8_8_0  -0.4999999999999998
    rx_1_8    cone_0_1_8_8_1  -0.793353340291236
    rx_1_8    cone_0_1_8_8_2  -0.6087614290087194
    rx_1_8    cone_0_1_8_8_3  -0.3826834323650912
    rx_1_8    cone_0_1_8_8_5  1
    rx_1_8    cone_0_1_8_9_0  -0.8660254037844384
    rx_1_8    cone_0_1_8_9_1  -0.3826834323650911
    rx_1_8    cone_0_1_8_9_5  0.8660254037844389
    rx_1_8    cone_0_1_8_10_0  -1
    rx_1_8    cone_0_1_8_10_5  0.5000000000000006
    rx_1_8    cone_0_1_8_11_0  -0.8660254037844389
    rx_1_8    sweep_0_1_7_xp_2  1
    rx_1_8    sweep_0_1_7_xn_2  -1
    rx_1_8    sweep_0_1_8_xp_0  1
    rx_1_8    sweep_0_1_8_xp_1  1
    rx_1_8    sweep_0_1_8_xn_0  -1
    rx_1_8    sweep_0_1_8_xn_1  -1
    rx_1_8    target_0_8_1  1
    rx_1_8    target_0_8_3  -1
    rx_1_8    target_1_8_1  1
    rx_1_8    target_1_8_3  -1
    rx_1_8    target_2_8_1  1
    rx_1_8    target_2_8_3  -1
    ry_1_8    dy_def_1_7  -1
    ry_1_8    dy_def_1_8  1
    ry_1_8    cone_0_1_8_0_0  -0.8660254037844387
    ry_1_8    cone_0_1_8_0_5  0.8660254037844387
    ry_1_8    cone_0_1_8_1_0  -1
    ry_1_8    cone_0_1_8_1_5  0.5000000000000001
    ry_1_8    cone_0_1_8_2_0  -0.8660254037844387
    ry_1_8    cone_0_1_8_3_0  -0.4999999999999998
    ry_1_8    cone_0_1_8_3_5  -0.5000000000000003
    ry_1_8    cone_0_1_8_4_5  -0.8660254037844385
    ry_1_8    cone_0_1_8_5_0  0.5000000000000004
    ry_1_8    cone_0_1_8_5_5  -1
    ry_1_8    cone_0_1_8_6_0  0.8660254037844387
    ry_1_8    cone_0_1_8_6_4  -0.3826834323650906
    ry_1_8    cone_0_1_8_6_5  -0.8660254037844386
    ry_1_8    cone_0_1_8_7_0  1
    ry_1_8    cone_0_1_8_7_2  -0.3826834323650897
    ry_1_8    cone_0_1_8_7_3  -0.6087614290087194
    ry_1_8    cone_0_1_8_7_4  -0.7933533402912364
    ry_1_8    cone_0_1_8_7_5  -0.5000000000000006
    ry_1_8    cone_0_1_8_8_0  0.8660254037844387
    ry_1_8    cone_0_1_8_8_1  -0.6087614290087197
    ry_1_8    cone_0_1_8_8_2  -0.7933533402912362
    ry_1_8    cone_0_1_8_8_3  -0.9238795325112862
    ry_1_8    cone_0_1_8_9_0  0.5000000000000006
    ry_1_8    cone_0_1_8_9_1  -0.9238795325112862
    ry_1_8    cone_0_1_8_9_5  0.4999999999999994
    ry_1_8    cone_0_1_8_10_5  0.8660254037844384
    ry_1_8    cone_0_1_8_11_0  -0.4999999999999994
    ry_1_8    cone_0_1_8_11_5  1
    ry_1_8    sweep_0_1_7_yp_2  1
    ry_1_8    sweep_0_1_7_yn_2  -1
    ry_1_8    sweep_0_1_8_yp_0  1
    ry_1_8    sweep_0_1_8_yp_1  1
    ry_1_8    sweep_0_1_8_yn_0  -1
    ry_1_8    sweep_0_1_8_yn_1  -1
    ry_1_8    target_0_8_0  -1
    ry_1_8    target_0_8_2  1
    ry_1_8    target_1_8_0  -1
    ry_1_8    target_1_8_2  1
    ry_1_8    target_2_8_0  -1
    ry_1_8    target_2_8_2  1
    xi_1_8    speed_update_1_7  1
    xi_1_8    sigma_def_1_8  -4
    xi_1_8    speed_update_1_8  -1
    xi_1_8    lead_x_up_1_8_0  -2
    xi_1_8    lead_x_lo_1_8_0  2
    xi_1_8    lead_x_up_1_8_1  -1.7320508075688774
    xi_1_8    lead_x_lo_1_8_1  1.7320508075688774
    xi_1_8    lead_y_up_1_8_1  -0.9999999999999999
    xi_1_8    lead_y_lo_1_8_1  0.9999999999999999
    xi_1_8    lead_x_up_1_8_2  -1.0000000000000002
    xi_1_8    lead_x_lo_1_8_2  1.0000000000000002
    xi_1_8    lead_y_up_1_8_2  -1.7320508075688772
    xi_1_8    lead_y_lo_1_8_2  1.7320508075688772
    xi_1_8    lead_y_up_1_8_3  -2
    xi_1_8    lead_y_lo_1_8_3  2
    xi_1_8    lead_x_up_1_8_4  0.9999999999999996
    xi_1_8    lead_x_lo_1_8_4  -0.9999999999999996
    xi_1_8    lead_y_up_1_8_4  -1.7320508075688774
    xi_1_8    lead_y_lo_1_8_4  1.7320508075688774
    xi_1_8    lead_x_up_1_8_5  1.7320508075688774
    xi_1_8    lead_x_lo_1_8_5  -1.7320508075688774
    xi_1_8    lead_y_up_1_8_5  -0.9999999999999999
    xi_1_8    lead_y_lo_1_8_5  0.9999999999999999
    xi_1_8    lead_x_up_1_8_6  2
    xi_1_8    lead_x_lo_1_8_6  -2
    xi_1_8    lead_x_up_1_8_7  1.7320508075688776
    xi_1_8    lead_x_lo_1_8_7  -1.7320508075688776
    xi_1_8    lead_y_up_1_8_7  0.9999999999999994
    xi_1_8    lead_y_lo_1_8_7  -0.9999999999999994
    xi_1_8    lead_x_up_1_8_8  1.0000000000000009
    xi_1_8    lead_x_lo_1_8_8  -1.0000000000000009
    xi_1_8    lead_y_up_1_8_8  1.7320508075688767
    xi_1_8    lead_y_lo_1_8_8  -1.7320508075688767
    xi_1_8    lead_y_up_1_8_9  2
    xi_1_8    lead_y_lo_1_8_9  -2
    xi_1_8    lead_x_up_1_8_10  -1.0000000000000002
    xi_1_8    lead_x_lo_1_8_10  1.0000000000000002
    xi_1_8    lead_y_up_1_8_10  1.7320508075688772
    xi_1_8    lead_y_lo_1_8_10  -1.7320508075688772
    xi_1_8    lead_x_up_1_8_11  -1.7320508075688767
    xi_1_8    lead_x_lo_1_8_11  1.7320508075688767
    xi_1_8    lead_y_up_1_8_11  1.0000000000000009
    xi_1_8    lead_y_lo_1_8_11  -1.0000000000000009
    rx_1_9    dx_def_1_8  -1
    rx_1_9    dx_def_1_9  1
    rx_1_9    cone_0_1_9_0_0  -0.4999999999999998
    rx_1_9    cone_0_1_9_0_5  -0.4999999999999998
    rx_1_9    cone_0_1_9_1_5  -0.8660254037844385
    rx_1_9    cone_0_1_9_2_0  0.4999999999999999
    rx_1_9    cone_0_1_9_2_5  -1
    rx_1_9    cone_0_1_9_3_0  0.8660254037844387
    rx_1_9    cone_0_1_9_3_5  -0.8660254037844385
    rx_1_9    cone_0_1_9_4_0  1
    rx_1_9    cone_0_1_9_4_5  -0.5000000000000003
    rx_1_9    cone_0_1_9_5_0  0.8660254037844384
    rx_1_9    cone_0_1_9_6_0  0.4999999999999998
    rx_1_9    cone_0_1_9_6_4  -0.9238795325112864
    rx_1_9    cone_0_1_9_6_5  0.5000000000000002
    rx_1_9    cone_0_1_9_7_2  -0.9238795325112867
    rx_1_9    cone_0_1_9_7_3  -0.793353340291236
    rx_1_9    cone_0_1_9_7_4  -0.6087614290087191
    rx_1_9    cone_0_1_9_7_5  0.8660254037844384
    rx_1_9    cone_0_1_9_8_0  -0.4999999999999998
    rx_1_9    cone_0_1_9_8_1  -0.793353340291236
    rx_1_9    cone_0_1_9_8_2  -0.6087614290087194
    rx_1_9    cone_0_1_9_8_3  -0.3826834323650912
    rx_1_9    cone_0_1_9_8_5  1
    rx_1_9    cone_0_1_9_9_0  -0.8660254037844384
    rx_1_9    cone_0_1_9_9_1  -0.3826834323650911
    rx_1_9    cone_0_1_9_9_5  0.8660254037844389
    rx_1_9    cone_0_1_9_10_0  -1
    rx_1_9    cone_0_1_9_10_5  0.5000000000000006
    rx_1_9    cone_0_1_9_11_0  -0.8660254037844389
    rx_1_9    sweep_0_1_8_xp_2  1
    rx_1_9    sweep_0_1_8_xn_2  -1
    rx_1_9    sweep_0_1_9_xp_0  1
    rx_1_9    sweep_0_1_9_xp_1  1
    rx_1_9    sweep_0_1_9_xn_0  -1
    rx_1_9    sweep_0_1_9_xn_1  -1
    rx_1_9    target_0_9_1  1
    rx_1_9    target_0_9_3  -1
    rx_1_9    target_1_9_1  1
    rx_1_9    target_1_9_3  -1
    rx_1_9    target_2_9_1  1
    rx_1_9    target_2_9_3  -1
    ry_1_9    dy_def_1_8  -1
    ry_1_9    dy_def_1_9  1
    ry_1_9    cone_0_1_9_0_0  -0.8660254037844387
    ry_1_9    cone_0_1_9_0_5  0.8660254037844387
    ry_1_9    cone_0_1_9_1_0  -1
    ry_1_9    cone_0_1_9_1_5  0.5000000000000001
    ry_1_9    cone_0_1_9_2_0  -0.8660254037844387
    ry_1_9    cone_0_1_9_3_0  -0.4999999999999998
    ry_1_9    cone_0_1_9_3_5  -0.5000000000000003
    ry_1_9    cone_0_1_9_4_5  -0.8660254037844385
    ry_1_9    cone_0_1_9_5_0  0.5000000000000004
    ry_1_9    cone_0_1_9_5_5  -1
    ry_1_9    cone_0_1_9_6_0  0.8660254037844387
    ry_1_9    cone_0_1_9_6_4  -0.3826834323650906
    ry_1_9    cone_0_1_9_6_5  -0.8660254037844386
    ry_1_9    cone_0_1_9_7_0  1
    ry_1_9    cone_0_1_9_7_2  -0.3826834323650897
    ry_1_9    cone_0_1_9_7_3  -0.6087614290087194
    ry_1_9    cone_0_1_9_7_4  -0.7933533402912364
    ry_1_9    cone_0_1_9_7_5  -0.5000000000000006
    ry_1_9    cone_0_1_9_8_0  0.8660254037844387
    ry_1_9    cone_0_1_9_8_1  -0.6087614290087197
    ry_1_9    cone_0_1_9_8_2  -0.7933533402912362
    ry_1_9    cone_0_1_9_8_3  -0.9238795325112862
    ry_1_9    cone_0_1_9_9_0  0.5000000000000006
    ry_1_9    cone_0_1_9_9_1  -0.9238795325112862
    ry_1_9    cone_0_1_9_9_5  0.4999999999999994
    ry_1_9    cone_0_1_9_10_5  0.8660254037844384
    ry_1_9    cone_0_1_9_11_0  -0.4999999999999994
    ry_1_9    cone_0_1_9_11_5  1
    ry_1_9    sweep_0_1_8_yp_2  1
    ry_1_9    sweep_0_1_8_yn_2  -1
    ry_1_9    sweep_0_1_9_yp_0  1
    ry_1_9    sweep_0_1_9_yp_1  1
    ry_1_9    sweep_0_1_9_yn_0  -1
    ry_1_9    sweep_0_1_9_yn_1  -1
    ry_1_9    target_0_9_0  -1
    ry_1_9    target_0_9_2  1
    ry_1_9    target_1_9_0  -1
    ry_1_9    target_1_9_2  1
    ry_1_9    target_2_9_0  -1
    ry_1_9    target_2_9_2  1
    xi_1_9    speed_update_1_8  1
    xi_1_9    sigma_def_1_9  -4
    xi_1_9    speed_update_1_9  -1
    xi_1_9    lead_x_up_1_9_0  -2
    xi_1_9    lead_x_lo_1_9_0  2
    xi_1_9    lead_x_up_1_9_1  -1.7320508075688774
    xi_1_9    lead_x_lo_1_9_1  1.7320508075688774
    xi_1_9    lead_y_up_1_9_1  -0.9999999999999999
    xi_1_9    lead_y_lo_1_9_1  0.9999999999999999
    xi_1_9    lead_x_up_1_9_2  -1.0000000000000002
    xi_1_9    lead_x_lo_1_9_2  1.0000000000000002
    xi_1_9    lead_y_up_1_9_2  -1.7320508075688772
    xi_1_9    lead_y_lo_1_9_2  1.7320508075688772
    xi_1_9    lead_y_up_1_9_3  -2
    xi_1_9    lead_y_lo_1_9_3  2
    xi_1_9    lead_x_up_1_9_4  0.9999999999999996
    xi_1_9    lead_x_lo_1_9_4  -0.9999999999999996
    xi_1_9    lead_y_up_1_9_4  -1.7320508075688774
    xi_1_9    lead_y_lo_1_9_4  1.7320508075688774
    xi_1_9    lead_x_up_1_9_5  1.7320508075688774
    xi_1_9    lead_x_lo_1_9_5  -1.7320508075688774
    xi_1_9    lead_y_up_1_9_5  -0.9999999999999999
    xi_1_9    lead_y_lo_1_9_5  0.9999999999999999
    xi_1_9    lead_x_up_1_9_6  2
    xi_1_9    lead_x_lo_1_9_6  -2
    xi_1_9    lead_x_up_1_9_7  1.7320508075688776
    xi_1_9    lead_x_lo_1_9_7  -1.7320508075688776
    xi_1_9    lead_y_up_1_9_7  0.9999999999999994
    xi_1_9    lead_y_lo_1_9_7  -0.9999999999999994
    xi_1_9    lead_x_up_1_9_8  1.0000000000000009
    xi_1_9    lead_x_lo_1_9_8  -1.0000000000000009
    xi_1_9    lead_y_up_1_9_8  1.7320508075688767
    xi_1_9    lead_y_lo_1_9_8  -1.7320508075688767
    xi_1_9    lead_y_up_1_9_9  2
    xi_1_9    lead_y_lo_1_9_9  -2
    xi_1_9    lead_x_up_1_9_10  -1.0000000000000002
    xi_1_9    lead_x_lo_1_9_10  1.0000000000000002
    xi_1_9    lead_y_up_1_9_10  1.7320508075688772
    xi_1_9    lead_y_lo_1_9_10  -1.7320508075688772
    xi_1_9    lead_x_up_1_9_11  -1.7320508075688767
    xi_1_9    lead_x_lo_1_9_11  1.7320508075688767
    xi_1_9    lead_y_up_1_9_11  1.0000000000000009
    xi_1_9    lead_y_lo_1_9_11  -1.0000000000000009
    rx_1_10   dx_def_1_9  -1
    rx_1_10   dx_def_1_10  1
    rx_1_10   cone_0_1_10_0_0  -0.4999999999999998
    rx_1_10   cone_0_1_10_0_5  -0.4999999999999998
    rx_1_10   cone_0_1_10_1_5  -0.8660254037844385
    rx_1_10   cone_0_1_10_2_0  0.4999999999999999
    rx_1_10   cone_0_1_10_2_5  -1
    rx_1_10   cone_0_1_10_3_0  0.8660254037844387
    rx_1_10   cone_0_1_10_3_5  -0.8660254037844385
    rx_1_10   cone_0_1_10_4_0  1
    rx_1_10   cone_0_1_10_4_5  -0.5000000000000003
    rx_1_10   cone_0_1_10_5_0  0.8660254037844384
    rx_1_10   cone_0_1_10_6_0  0.4999999999999998
    rx_1_10   cone_0_1_10_6_4  -0.9238795325112864
    rx_1_10   cone_0_1_10_6_5  0.5000000000000002
    rx_1_10   cone_0_1_10_7_2  -0.9238795325112867
    rx_1_10   cone_0_1_10_7_3  -0.793353340291236
    rx_1_10   cone_0_1_10_7_4  -0.6087614290087191
    rx_1_10   cone_0_1_10_7_5  0.8660254037844384
    rx_1_10   cone_0_1_10_8_0  -0.4999999999999998
    rx_1_10   cone_0_1_10_8_1  -0.793353340291236
    rx_1_10   cone_0_1_10_8_2  -0.6087614290087194
    rx_1_10   cone_0_1_10_8_3  -0.3826834323650912
    rx_1_10   cone_0_1_10_8_5  1
    rx_1_10   cone_0_1_10_9_0  -0.8660254037844384
    rx_1_10   cone_0_1_10_9_1  -0.3826834323650911
    rx_1_10   cone_0_1_10_9_5  0.8660254037844389
    rx_1_10   cone_0_1_10_10_0  -1
    rx_1_10   cone_0_1_10_10_5  0.5000000000000006
    rx_1_10   cone_0_1_10_11_0  -0.8660254037844389
    rx_1_10   sweep_0_1_9_xp_2  1
    rx_1_10   sweep_0_1_9_xn_2  -1
    rx_1_10   sweep_0_1_10_xp_0  1
    rx_1_10   sweep_0_1_10_xp_1  1
    rx_1_10   sweep_0_1_10_xn_0  -1
    rx_1_10   sweep_0_1_10_xn_1  -1
    rx_1_10   target_0_10_1  1
    rx_1_10   target_0_10_3  -1
    rx_1_10   target_1_10_1  1
    rx_1_10   target_1_10_3  -1
    rx_1_10   target_2_10_1  1
    rx_1_10   target_2_10_3  -1
    ry_1_10   dy_def_1_9  -1
    ry_1_10   dy_def_1_10  1
    ry_1_10   cone_0_1_10_0_0  -0.8660254037844387
    ry_1_10   cone_0_1_10_0_5  0.8660254037844387
    ry_1_10   cone_0_1_10_1_0  -1
    ry_1_10   cone_0_1_10_1_5  0.5000000000000001
    ry_1_10   cone_0_1_10_2_0  -0.8660254037844387
    ry_1_10   cone_0_1_10_3_0  -0.4999999999999998
    ry_1_10   cone_0_1_10_3_5  -0.5000000000000003
    ry_1_10   cone_0_1_10_4_5  -0.8660254037844385
    ry_1_10   cone_0_1_10_5_0  0.5000000000000004
    ry_1_10   cone_0_1_10_5_5  -1
    ry_1_10   cone_0_1_10_6_0  0.8660254037844387
    ry_1_10   cone_0_1_10_6_4  -0.3826834323650906
    ry_1_10   cone_0_1_10_6_5  -0.8660254037844386
    ry_1_10   cone_0_1_10_7_0  1
    ry_1_10   cone_0_1_10_7_2  -0.3826834323650897
    ry_1_10   cone_0_1_10_7_3  -0.6087614290087194
    ry_1_10   cone_0_1_10_7_4  -0.7933533402912364
    ry_1_10   cone_0_1_10_7_5  -0.5000000000000006
    ry_1_10   cone_0_1_10_8_0  0.8660254037844387
    ry_1_10   cone_0_1_10_8_1  -0.6087614290087197
    ry_1_10   cone_0_1_10_8_2  -0.7933533402912362
    ry_1_10   cone_0_1_10_8_3  -0.9238795325112862
    ry_1_10   cone_0_1_10_9_0  0.5000000000000006
    ry_1_10   cone_0_1_10_9_1  -0.9238795325112862
    ry_1_10   cone_0_1_10_9_5  0.4999999999999994
    ry_1_10   cone_0_1_10_10_5  0.8660254037844384
    ry_1_10   cone_0_1_10_11_0  -0.4999999999999994
    ry_1_10   cone_0_1_10_11_5  1
    ry_1_10   sweep_0_1_9_yp_2  1
    ry_1_10   sweep_0_1_9_yn_2  -1
    ry_1_10   sweep_0_1_10_yp_0  1
    ry_1_10   sweep_0_1_10_yp_1  1
    ry_1_10   sweep_0_1_10_yn_0  -1
    ry_1_10   sweep_0_1_10_yn_1  -1
    ry_1_10   target_0_10_0  -1
    ry_1_10   target_0_10_2  1
    ry_1_10   target_1_10_0  -1
    ry_1_10   target_1_10_2  1
    ry_1_10   target_2_10_0  -1
    ry_1_10   target_2_10_2  1
    xi_1_10   speed_update_1_9  1
    xi_1_10   sigma_def_1_10  -4
    xi_1_10   speed_update_1_10  -1
    xi_1_10   lead_x_up_1_10_0  -2
    xi_1_10   lead_x_lo_1_10_0  2
    xi_1_10   lead_x_up_1_10_1  -1.7320508075688774
    xi_1_10   lead_x_lo_1_10_1  1.7320508075688774
    xi_1_10   lead_y_up_1_10_1  -0.9999999999999999
    xi_1_10   lead_y_lo_1_10_1  0.9999999999999999
    xi_1_10   lead_x_up_1_10_2  -1.0000000000000002
    xi_1_10   lead_x_lo_1_10_2  1.0000000000000002
    xi_1_10   lead_y_up_1_10_2  -1.7320508075688772
    xi_1_10   lead_y_lo_1_10_2  1.7320508075688772
    xi_1_10   lead_y_up_1_10_3  -2
    xi_1_10   lead_y_lo_1_10_3  2
    xi_1_10   lead_x_up_1_10_4  0.9999999999999996
    xi_1_10   lead_x_lo_1_10_4  -0.9999999999999996
    xi_1_10   lead_y_up_1_10_4  -1.7320508075688774
    xi_1_10   lead_y_lo_1_10_4  1.7320508075688774
    xi_1_10   lead_x_up_1_10_5  1.7320508075688774
    xi_1_10   lead_x_lo_1_10_5  -1.7320508075688774
    xi_1_10   lead_y_up_1_10_5  -0.9999999999999999
    xi_1_10   lead_y_lo_1_10_5  0.9999999999999999
    xi_1_10   lead_x_up_1_10_6  2
    xi_1_10   lead_x_lo_1_10_6  -2
    xi_1_10   lead_x_up_1_10_7  1.7320508075688776
    xi_1_10   lead_x_lo_1_10_7  -1.7320508075688776
    xi_1_10   lead_y_up_1_10_7  0.9999999999999994
    xi_1_10   lead_y_lo_1_10_7  -0.9999999999999994
    xi_1_10   lead_x_up_1_10_8  1.0000000000000009
    xi_1_10   lead_x_lo_1_10_8  -1.0000000000000009
    xi_1_10   lead_y_up_1_10_8  1.7320508075688767
    xi_1_10   lead_y_lo_1_10_8  -1.7320508075688767
    xi_1_10   lead_y_up_1_10_9  2
    xi_1_10   lead_y_lo_1_10_9  -2
    xi_1_10   lead_x_up_1_10_10  -1.0000000000000002
    xi_1_10   lead_x_lo_1_10_10  1.0000000000000002
    xi_1_10   lead_y_up_1_10_10  1.7320508075688772
    xi_1_10   lead_y_lo_1_10_10  -1.7320508075688772
    xi_1_10   lead_x_up_1_10_11  -1.7320508075688767
    xi_1_10   lead_x_lo_1_10_11  1.7320508075688767
    xi_1_10   lead_y_up_1_10_11  1.0000000000000009
    xi_1_10   lead_y_lo_1_10_11  -1.0000000000000009
    rx_1_11   dx_def_1_10  -1
    rx_1_11   dx_def_1_11  1
    rx_1_11   cone_0_1_11_0_0  -0.4999999999999998
    rx_1_11   cone_0_1_11_0_5  -0.4999999999999998
    rx_1_11   cone_0_1_11_1_5  -0.8660254037844385
    rx_1_11   cone_0_1_11_2_0  0.4999999999999999
    rx_1_11   cone_0_1_11_2_5  -1
    rx_1_11   cone_0_1_11_3_0  0.8660254037844387
    rx_1_11   cone_0_1_11_3_5  -0.8660254037844385
    rx_1_11   cone_0_1_11_4_0  1
    rx_1_11   cone_0_1_11_4_5  -0.5000000000000003
    rx_1_11   cone_0_1_11_5_0  0.8660254037844384
    rx_1_11   cone_0_1_11_6_0  0.4999999999999998
    rx_1_11   cone_0_1_11_6_4  -0.9238795325112864
    rx_1_11   cone_0_1_11_6_5  0.5000000000000002
    rx_1_11   cone_0_1_11_7_2  -0.9238795325112867
    rx_1_11   cone_0_1_11_7_3  -0.793353340291236
    rx_1_11   cone_0_1_11_7_4  -0.6087614290087191
    rx_1_11   cone_0_1_11_7_5  0.8660254037844384
    rx_1_11   cone_0_1_11_8_0  -0.4999999999999998
    rx_1_11   cone_0_1_11_8_1  -0.793353340291236
    rx_1_11   cone_0_1_11_8_2  -0.6087614290087194
    rx_1_11   cone_0_1_11_8_3  -0.3826834323650912
    rx_1_11   cone_0_1_11_8_5  1
    rx_1_11   cone_0_1_11_9_0  -0.8660254037844384
    rx_1_11   cone_0_1_11_9_1  -0.3826834323650911
    rx_1_11   cone_0_1_11_9_5  0.8660254037844389
    rx_1_11   cone_0_1_11_10_0  -1
    rx_1_11   cone_0_1_11_10_5  0.5000000000000006
    rx_1_11   cone_0_1_11_11_0  -0.8660254037844389
    rx_1_11   sweep_0_1_10_xp_2  1
    rx_1_11   sweep_0_1_10_xn_2  -1
    rx_1_11   sweep_0_1_11_xp_0  1
    rx_1_11   sweep_0_1_11_xp_1  1
    rx_1_11   sweep_0_1_11_xn_0  -1
    rx_1_11   sweep_0_1_11_xn_1  -1
    rx_1_11   target_0_11_1  1
    rx_1_11   target_0_11_3  -1
    rx_1_11   target_1_11_1  1
    rx_1_11   target_1_11_3  -1
    rx_1_11   target_2_11_1  1
    rx_1_11   target_2_11_3  -1
    ry_1_11   dy_def_1_10  -1
    ry_1_11   dy_def_1_11  1
    ry_1_11   cone_0_1_11_0_0  -0.8660254037844387
    ry_1_11   cone_0_1_11_0_5  0.8660254037844387
    ry_1_11   cone_0_1_11_1_0  -1
    ry_1_11   cone_0_1_11_1_5  0.5000000000000001
    ry_1_11   cone_0_1_11_2_0  -0.8660254037844387
    ry_1_11   cone_0_1_11_3_0  -0.4999999999999998
    ry_1_11   cone_0_1_11_3_5  -0.5000000000000003
    ry_1_11   cone_0_1_11_4_5  -0.8660254037844385
    ry_1_11   cone_0_1_11_5_0  0.5000000000000004
    ry_1_11   cone_0_1_11_5_5  -1
    ry_1_11   cone_0_1_11_6_0  0.8660254037844387
    ry_1_11   cone_0_1_11_6_4  -0.3826834323650906
    ry_1_11   cone_0_1_11_6_5  -0.8660254037844386
    ry_1_11   cone_0_1_11_7_0  1
    ry_1_11   cone_0_1_11_7_2  -0.3826834323650897
    ry_1_11   cone_0_1_11_7_3  -0.6087614290087194
    ry_1_11   cone_0_1_11_7_4  -0.7933533402912364
    ry_1_11   cone_0_1_11_7_5  -0.5000000000000006
    ry_1_11   cone_0_1_11_8_0  0.8660254037844387
    ry_1_11   cone_0_1_11_8_1  -0.6087614290087197
    ry_1_11   cone_0_1_11_8_2  -0.7933533402912362
    ry_1_11   cone_0_1_11_8_3  -0.9238795325112862
    ry_1_11   cone_0_1_11_9_0  0.5000000000000006
    ry_1_11   cone_0_1_11_9_1  -0.9238795325112862
    ry_1_11   cone_0_1_11_9_5  0.4999999999999994
    ry_1_11   cone_0_1_11_10_5  0.8660254037844384
    ry_1_11   cone_0_1_11_11_0  -0.4999999999999994
    ry_1_11   cone_0_1_11_11_5  1
    ry_1_11   sweep_0_1_10_yp_2  1
    ry_1_11   sweep_0_1_10_yn_2  -1
    ry_1_11   sweep_0_1_11_yp_0  1
    ry_1_11   sweep_0_1_11_yp_1  1
    ry_1_11   sweep_0_1_11_yn_0  -1
    ry_1_11   sweep_0_1_11_yn_1  -1
    ry_1_11   target_0_11_0  -1
    ry_1_11   target_0_11_2  1
    ry_1_11   target_1_11_0  -1
    ry_1_11   target_1_11_2  1
    ry_1_11   target_2_11_0  -1
    ry_1_11   target_2_11_2  1
    xi_1_11   speed_update_1_10  1
    xi_1_11   sigma_def_1_11  -4
    xi_1_11   speed_update_1_11  -1
    xi_1_11   lead_x_up_1_11_0  -2
    xi_1_11   lead_x_lo_1_11_0  2
    xi_1_11   lead_x_up_1_11_1  -1.7320508075688774
    xi_1_11   lead_x_lo_1_11_1  1.7320508075688774
    xi_1_11   lead_y_up_1_11_1  -0.9999999999999999
    xi_1_11   lead_y_lo_1_11_1  0.9999999999999999
    xi_1_11   lead_x_up_1_11_2  -1.0000000000000002
    xi_1_11   lead_x_lo_1_11_2  1.0000000000000002
    xi_1_11   lead_y_up_1_11_2  -1.7320508075688772
    xi_1_11   lead_y_lo_1_11_2  1.7320508075688772
    xi_1_11   lead_y_up_1_11_3  -2
    xi_1_11   lead_y_lo_1_11_3  2
    xi_1_11   lead_x_up_1_11_4  0.9999999999999996
    xi_1_11   lead_x_lo_1_11_4  -0.9999999999999996
    xi_1_11   lead_y_up_1_11_4  -1.7320508075688774
    xi_1_11   lead_y_lo_1_11_4  1.7320508075688774
    xi_1_11   lead_x_up_1_11_5  1.7320508075688774
    xi_1_11   lead_x_lo_1_11_5  -1.7320508075688774
    xi_1_11   lead_y_up_1_11_5  -0.9999999999999999
    xi_1_11   lead_y_lo_1_11_5  0.9999999999999999
    xi_1_11   lead_x_up_1_11_6  2
    xi_1_11   lead_x_lo_1_11_6  -2
    xi_1_11   lead_x_up_1_11_7  1.7320508075688776
    xi_1_11   lead_x_lo_1_11_7  -1.7320508075688776
    xi_1_11   lead_y_up_1_11_7  0.9999999999999994
    xi_1_11   lead_y_lo_1_11_7  -0.9999999999999994
    xi_1_11   lead_x_up_1_11_8  1.0000000000000009
    xi_1_11   lead_x_lo_1_11_8  -1.0000000000000009
    xi_1_11   lead_y_up_1_11_8  1.7320508075688767
    xi_1_11   lead_y_lo_1_11_8  -1.7320508075688767
    xi_1_11   lead_y_up_1_11_9  2
    xi_1_11   lead_y_lo_1_11_9  -2
    xi_1_11   lead_x_up_1_11_10  -1.0000000000000002
    xi_1_11   lead_x_lo_1_11_10  1.0000000000000002
    xi_1_11   lead_y_up_1_11_10  1.7320508075688772
    xi_1_11   lead_y_lo_1_11_10  -1.7320508075688772
    xi_1_11   lead_x_up_1_11_11  -1.7320508075688767
    xi_1_11   lead_x_lo_1_11_11  1.7320508075688767
    xi_1_11   lead_y_up_1_11_11  1.0000000000000009
    xi_1_11   lead_y_lo_1_11_11  -1.0000000000000009
    rx_1_12   dx_def_1_11  -1
    rx_1_12   cone_0_1_12_0_0  -0.4999999999999998
    rx_1_12   cone_0_1_12_0_5  -0.4999999999999998
    rx_1_12   cone_0_1_12_1_5  -0.8660254037844385
    rx_1_12   cone_0_1_12_2_0  0.4999999999999999
    rx_1_12   cone_0_1_12_2_5  -1
    rx_1_12   cone_0_1_12_3_0  0.8660254037844387
    rx_1_12   cone_0_1_12_3_5  -0.8660254037844385
    rx_1_12   cone_0_1_12_4_0  1
    rx_1_12   cone_0_1_12_4_5  -0.5000000000000003
    rx_1_12   cone_0_1_12_5_0  0.8660254037844384
    rx_1_12   cone_0_1_12_6_0  0.4999999999999998
    rx_1_12   cone_0_1_12_6_4  -0.9238795325112864
    rx_1_12   cone_0_1_12_6_5  0.5000000000000002
    rx_1_12   cone_0_1_12_7_2  -0.9238795325112867
    rx_1_12   cone_0_1_12_7_3  -0.793353340291236
    rx_1_12   cone_0_1_12_7_4  -0.6087614290087191
    rx_1_12   cone_0_1_12_7_5  0.8660254037844384
    rx_1_12   cone_0_1_12_8_0  -0.4999999999999998
    rx_1_12   cone_0_1_12_8_1  -0.793353340291236
    rx_1_12   cone_0_1_12_8_2  -0.6087614290087194
    rx_1_12   cone_0_1_12_8_3  -0.3826834323650912
    rx_1_12   cone_0_1_12_8_5  1
    rx_1_12   cone_0_1_12_9_0  -0.8660254037844384
    rx_1_12   cone_0_1_12_9_1  -0.3826834323650911
    rx_1_12   cone_0_1_12_9_5  0.8660254037844389
    rx_1_12   cone_0_1_12_10_0  -1
    rx_1_12   cone_0_1_12_10_5  0.5000000000000006
    rx_1_12   cone_0_1_12_11_0  -0.8660254037844389
    rx_1_12   sweep_0_1_11_xp_2  1
    rx_1_12   sweep_0_1_11_xn_2  -1
    rx_1_12   target_0_12_1  1
    rx_1_12   target_0_12_3  -1
    rx_1_12   target_1_12_1  1
    rx_1_12   target_1_12_3  -1
    rx_1_12   target_2_12_1  1
    rx_1_12   target_2_12_3  -1
    ry_1_12   dy_def_1_11  -1
    ry_1_12   cone_0_1_12_0_0  -0.8660254037844387
    ry_1_12   cone_0_1_12_0_5  0.8660254037844387
    ry_1_12   cone_0_1_12_1_0  -1
    ry_1_12   cone_0_1_12_1_5  0.5000000000000001
    ry_1_12   cone_0_1_12_2_0  -0.8660254037844387
    ry_1_12   cone_0_1_12_3_0  -0.4999999999999998
    ry_1_12   cone_0_1_12_3_5  -0.5000000000000003
    ry_1_12   cone_0_1_12_4_5  -0.8660254037844385
    ry_1_12   cone_0_1_12_5_0  0.5000000000000004
    ry_1_12   cone_0_1_12_5_5  -1
    ry_1_12   cone_0_1_12_6_0  0.8660254037844387
    ry_1_12   cone_0_1_12_6_4  -0.3826834323650906
    ry_1_12   cone_0_1_12_6_5  -0.8660254037844386
    ry_1_12   cone_0_1_12_7_0  1
    ry_1_12   cone_0_1_12_7_2  -0.3826834323650897
    ry_1_12   cone_0_1_12_7_3  -0.6087614290087194
    ry_1_12   cone_0_1_12_7_4  -0.7933533402912364
    ry_1_12   cone_0_1_12_7_5  -0.5000000000000006
    ry_1_12   cone_0_1_12_8_0  0.8660254037844387
    ry_1_12   cone_0_1_12_8_1  -0.6087614290087197
    ry_1_12   cone_0_1_12_8_2  -0.7933533402912362
    ry_1_12   cone_0_1_12_8_3  -0.9238795325112862
    ry_1_12   cone_0_1_12_9_0  0.5000000000000006
    ry_1_12   cone_0_1_12_9_1  -0.9238795325112862
    ry_1_12   cone_0_1_12_9_5  0.4999999999999994
    ry_1_12   cone_0_1_12_10_5  0.8660254037844384
    ry_1_12   cone_0_1_12_11_0  -0.4999999999999994
    ry_1_12   cone_0_1_12_11_5  1
    ry_1_12   sweep_0_1_11_yp_2  1
    ry_1_12   sweep_0_1_11_yn_2  -1
    ry_1_12   target_0_12_0  -1
    ry_1_12   target_0_12_2  1
    ry_1_12   target_1_12_0  -1
    ry_1_12   target_1_12_2  1
    ry_1_12   target_2_12_0  -1
    ry_1_12   target_2_12_2  1
    xi_1_12   speed_update_1_11  1
    MARKER0002  'MARKER'  'INTORG'
    bori_1_0_0  ori_onehot_1_0  1
    bori_1_0_1  ori_onehot_1_0  1
    bori_1_0_2  ori_onehot_1_0  1
    bori_1_0_3  ori_onehot_1_0  1
    bori_1_0_4  ori_onehot_1_0  1
    bori_1_0_5  ori_onehot_1_0  1
    bori_1_0_6  ori_onehot_1_0  1
    bori_1_0_7  ori_onehot_1_0  1
    bori_1_0_7  dyn_hull_up_1_0_7  -0.88
    bori_1_0_7  flow_out_1_0_7  -1
    bori_1_0_8  ori_onehot_1_0  1
    bori_1_0_9  ori_onehot_1_0  1
    bori_1_0_10  ori_onehot_1_0  1
    bori_1_0_11  ori_onehot_1_0  1
    bori_1_1_0  ori_onehot_1_1  1
    bori_1_1_0  dyn_hull_up_1_1_0  -0.88
    bori_1_1_0  lead_x_up_1_1_0  0.44
    bori_1_1_0  lead_x_lo_1_1_0  0.88
    bori_1_1_0  lead_y_up_1_1_0  0.44
    bori_1_1_0  lead_y_lo_1_1_0  0.44
    bori_1_1_0  flow_in_1_0_0  -1
    bori_1_1_0  flow_out_1_1_0  -1
    bori_1_1_1  ori_onehot_1_1  1
    bori_1_1_1  dyn_hull_up_1_1_1  -0.88
    bori_1_1_1  lead_x_up_1_1_1  0.44
    bori_1_1_1  lead_x_lo_1_1_1  0.821051177665153
    bori_1_1_1  lead_y_up_1_1_1  0.44
    bori_1_1_1  lead_y_lo_1_1_1  0.6599999999999999
    bori_1_1_1  flow_in_1_0_1  -1
    bori_1_1_1  flow_out_1_1_1  -1
    bori_1_1_2  ori_onehot_1_1  1
    bori_1_1_2  dyn_hull_up_1_1_2  -0.88
    bori_1_1_2  lead_x_up_1_1_2  0.44
    bori_1_1_2  lead_x_lo_1_1_2  0.66
    bori_1_1_2  lead_y_up_1_1_2  0.44
    bori_1_1_2  lead_y_lo_1_1_2  0.821051177665153
    bori_1_1_2  flow_in_1_0_2  -1
    bori_1_1_2  flow_out_1_1_2  -1
    bori_1_1_3  ori_onehot_1_1  1
    bori_1_1_3  dyn_hull_up_1_1_3  -0.88
    bori_1_1_3  lead_x_up_1_1_3  0.44
    bori_1_1_3  lead_x_lo_1_1_3  0.44
    bori_1_1_3  lead_y_up_1_1_3  0.44
    bori_1_1_3  lead_y_lo_1_1_3  0.88
    bori_1_1_3  flow_in_1_0_3  -1
    bori_1_1_3  flow_out_1_1_3  -1
    bori_1_1_4  ori_onehot_1_1  1
    bori_1_1_4  dyn_hull_up_1_1_4  -0.88
    bori_1_1_4  lead_x_up_1_1_4  0.6599999999999999
    bori_1_1_4  lead_x_lo_1_1_4  0.44
    bori_1_1_4  lead_y_up_1_1_4  0.44
    bori_1_1_4  lead_y_lo_1_1_4  0.821051177665153
    bori_1_1_4  flow_in_1_0_4  -1
    bori_1_1_4  flow_out_1_1_4  -1
    bori_1_1_5  ori_onehot_1_1  1
    bori_1_1_5  dyn_hull_up_1_1_5  -0.88
    bori_1_1_5  lead_x_up_1_1_5  0.821051177665153
    bori_1_1_5  lead_x_lo_1_1_5  0.44
    bori_1_1_5  lead_y_up_1_1_5  0.44
    bori_1_1_5  lead_y_lo_1_1_5  0.6599999999999999
    bori_1_1_5  flow_in_1_0_5  -1
    bori_1_1_5  flow_out_1_1_5  -1
    bori_1_1_6  ori_onehot_1_1  1
    bori_1_1_6  dyn_hull_up_1_1_6  -0.88
    bori_1_1_6  lead_x_up_1_1_6  0.88
    bori_1_1_6  lead_x_lo_1_1_6  0.44
    bori_1_1_6  lead_y_up_1_1_6  0.44
    bori_1_1_6  lead_y_lo_1_1_6  0.44
    bori_1_1_6  flow_in_1_0_6  -1
    bori_1_1_6  flow_out_1_1_6  -1
    bori_1_1_7  ori_onehot_1_1  1
    bori_1_1_7  dyn_hull_up_1_1_7  -0.88
    bori_1_1_7  lead_x_up_1_1_7  0.821051177665153
    bori_1_1_7  lead_x_lo_1_1_7  0.44
    bori_1_1_7  lead_y_up_1_1_7  0.6599999999999999
    bori_1_1_7  lead_y_lo_1_1_7  0.44
    bori_1_1_7  flow_in_1_0_7  -1
    bori_1_1_7  flow_out_1_1_7  -1
    bori_1_1_8  ori_onehot_1_1  1
    bori_1_1_8  dyn_hull_up_1_1_8  -0.88
    bori_1_1_8  lead_x_up_1_1_8  0.6600000000000001
    bori_1_1_8  lead_x_lo_1_1_8  0.44
    bori_1_1_8  lead_y_up_1_1_8  0.8210511776651529
    bori_1_1_8  lead_y_lo_1_1_8  0.44
    bori_1_1_8  flow_in_1_0_8  -1
    bori_1_1_8  flow_out_1_1_8  -1
    bori_1_1_9  ori_onehot_1_1  1
    bori_1_1_9  dyn_hull_up_1_1_9  -0.88
    bori_1_1_9  lead_x_up_1_1_9  0.44
    bori_1_1_9  lead_x_lo_1_1_9  0.44
    bori_1_1_9  lead_y_up_1_1_9  0.88
    bori_1_1_9  lead_y_lo_1_1_9  0.44
    bori_1_1_9  flow_in_1_0_9  -1
    bori_1_1_9  flow_out_1_1_9  -1
    bori_1_1_10  ori_onehot_1_1  1
    bori_1_1_10  dyn_hull_up_1_1_10  -0.88
    bori_1_1_10  lead_x_up_1_1_10  0.44
    bori_1_1_10  lead_x_lo_1_1_10  0.66
    bori_1_1_10  lead_y_up_1_1_10  0.821051177665153
    bori_1_1_10  lead_y_lo_1_1_10  0.44
    bori_1_1_10  flow_in_1_0_10  -1
    bori_1_1_10  flow_out_1_1_10  -1
    bori_1_1_11  ori_onehot_1_1  1
    bori_1_1_11  dyn_hull_up_1_1_11  -0.88
    bori_1_1_11  lead_x_up_1_1_11  0.44
    bori_1_1_11  lead_x_lo_1_1_11  0.8210511776651529
    bori_1_1_11  lead_y_up_1_1_11  0.6600000000000001
    bori_1_1_11  lead_y_lo_1_1_11  0.44
    bori_1_1_11  flow_in_1_0_11  -1
    bori_1_1_11  flow_out_1_1_11  -1
    bori_1_2_0  ori_onehot_1_2  1
    bori_1_2_0  dyn_hull_up_1_2_0  -0.88
    bori_1_2_0  lead_x_up_1_2_0  0.44
    bori_1_2_0  lead_x_lo_1_2_0  0.88
    bori_1_2_0  lead_y_up_1_2_0  0.44
    bori_1_2_0  lead_y_lo_1_2_0  0.44
    bori_1_2_0  flow_in_1_1_0  -1
    bori_1_2_0  flow_out_1_2_0  -1
    bori_1_2_1  ori_onehot_1_2  1
    bori_1_2_1  dyn_hull_up_1_2_1  -0.88
    bori_1_2_1  lead_x_up_1_2_1  0.44
    bori_1_2_1  lead_x_lo_1_2_1  0.821051177665153
    bori_1_2_1  lead_y_up_1_2_1  0.44
    bori_1_2_1  lead_y_lo_1_2_1  0.6599999999999999
    bori_1_2_1  flow_in_1_1_1  -1
    bori_1_2_1  flow_out_1_2_1  -1
    bori_1_2_2  ori_onehot_1_2  1
    bori_1_2_2  dyn_hull_up_1_2_2  -0.88
    bori_1_2_2  lead_x_up_1_2_2  0.44
    bori_1_2_2  lead_x_lo_1_2_2  0.66
    bori_1_2_2  lead_y_up_1_2_2  0.44
    bori_1_2_2  lead_y_lo_1_2_2  0.821051177665153
    bori_1_2_2  flow_in_1_1_2  -1
    bori_1_2_2  flow_out_1_2_2  -1
    bori_1_2_3  ori_onehot_1_2  1
    bori_1_2_3  dyn_hull_up_1_2_3  -0.88
    bori_1_2_3  lead_x_up_1_2_3  0.44
    bori_1_2_3  lead_x_lo_1_2_3  0.44
    bori_1_2_3  lead_y_up_1_2_3  0.44
    bori_1_2_3  lead_y_lo_1_2_3  0.88
    bori_1_2_3  flow_in_1_1_3  -1
    bori_1_2_3  flow_out_1_2_3  -1
    bori_1_2_4  ori_onehot_1_2  1
    bori_1_2_4  dyn_hull_up_1_2_4  -0.88
    bori_1_2_4  lead_x_up_1_2_4  0.6599999999999999
    bori_1_2_4  lead_x_lo_1_2_4  0.44
    bori_1_2_4  lead_y_up_1_2_4  0.44
    bori_1_2_4  lead_y_lo_1_2_4  0.821051177665153
    bori_1_2_4  flow_in_1_1_4  -1
    bori_1_2_4  flow_out_1_2_4  -1
    bori_1_2_5  ori_onehot_1_2  1
    bori_1_2_5  dyn_hull_up_1_2_5  -0.88
    bori_1_2_5  lead_x_up_1_2_5  0.821051177665153
    bori_1_2_5  lead_x_lo_1_2_5  0.44
    bori_1_2_5  lead_y_up_1_2_5  0.44
    bori_1_2_5  lead_y_lo_1_2_5  0.6599999999999999
    bori_1_2_5  flow_in_1_1_5  -1
    bori_1_2_5  flow_out_1_2_5  -1
    bori_1_2_6  ori_onehot_1_2  1
    bori_1_2_6  dyn_hull_up_1_2_6  -0.88
    bori_1_2_6  lead_x_up_1_2_6  0.88
    bori_1_2_6  lead_x_lo_1_2_6  0.44
    bori_1_2_6  lead_y_up_1_2_6  0.44
    bori_1_2_6  lead_y_lo_1_2_6  0.44
    bori_1_2_6  flow_in_1_1_6  -1
    bori_1_2_6  flow_out_1_2_6  -1
    bori_1_2_7  ori_onehot_1_2  1
    bori_1_2_7  dyn_hull_up_1_2_7  -0.88
    bori_1_2_7  lead_x_up_1_2_7  0.821051177665153
    bori_1_2_7  lead_x_lo_1_2_7  0.44
    bori_1_2_7  lead_y_up_1_2_7  0.6599999999999999
    bori_1_2_7  lead_y_lo_1_2_7  0.44
    bori_1_2_7  flow_in_1_1_7  -1
    bori_1_2_7  flow_out_1_2_7  -1
    bori_1_2_8  ori_onehot_1_2  1
    bori_1_2_8  dyn_hull_up_1_2_8  -0.88
    bori_1_2_8  lead_x_up_1_2_8  0.6600000000000001
    bori_1_2_8  lead_x_lo_1_2_8  0.44
    bori_1_2_8  lead_y_up_1_2_8  0.8210511776651529
    bori_1_2_8  lead_y_lo_1_2_8  0.44
    bori_1_2_8  flow_in_1_1_8  -1
    bori_1_2_8  flow_out_1_2_8  -1
    bori_1_2_9  ori_onehot_1_2  1
    bori_1_2_9  dyn_hull_up_1_2_9  -0.88
    bori_1_2_9  lead_x_up_1_2_9  0.44
    bori_1_2_9  lead_x_lo_1_2_9  0.44
    bori_1_2_9  lead_y_up_1_2_9  0.88
    bori_1_2_9  lead_y_lo_1_2_9  0.44
    bori_1_2_9  flow_in_1_1_9  -1
    bori_1_2_9  flow_out_1_2_9  -1
    bori_1_2_10  ori_onehot_1_2  1
    bori_1_2_10  dyn_hull_up_1_2_10  -0.88
    bori_1_2_10  lead_x_up_1_2_10  0.44
    bori_1_2_10  lead_x_lo_1_2_10  0.66
    bori_1_2_10  lead_y_up_1_2_10  0.821051177665153
    bori_1_2_10  lead_y_lo_1_2_10  0.44
    bori_1_2_10  flow_in_1_1_10  -1
    bori_1_2_10  flow_out_1_2_10  -1
    bori_1_2_11  ori_onehot_1_2  1
    bori_1_2_11  dyn_hull_up_1_2_11  -0.88
    bori_1_2_11  lead_x_up_1_2_11  0.44
    bori_1_2_11  lead_x_lo_1_2_11  0.8210511776651529
    bori_1_2_11  lead_y_up_1_2_11  0.6600000000000001
    bori_1_2_11  lead_y_lo_1_2_11  0.44
    bori_1_2_11  flow_in_1_1_11  -1
    bori_1_2_11  flow_out_1_2_11  -1
    bori_1_3_0  ori_onehot_1_3  1
    bori_1_3_0  dyn_hull_up_1_3_0  -0.88
    bori_1_3_0  lead_x_up_1_3_0  0.44
    bori_1_3_0  lead_x_lo_1_3_0  0.88
    bori_1_3_0  lead_y_up_1_3_0  0.44
    bori_1_3_0  lead_y_lo_1_3_0  0.44
    bori_1_3_0  flow_in_1_2_0  -1
    bori_1_3_0  flow_out_1_3_0  -1
    bori_1_3_1  ori_onehot_1_3  1
    bori_1_3_1  dyn_hull_up_1_3_1  -0.88
    bori_1_3_1  lead_x_up_1_3_1  0.44
    bori_1_3_1  lead_x_lo_1_3_1  0.821051177665153
    bori_1_3_1  lead_y_up_1_3_1  0.44
    bori_1_3_1  lead_y_lo_1_3_1  0.6599999999999999
    bori_1_3_1  flow_in_1_2_1  -1
    bori_1_3_1  flow_out_1_3_1  -1
    bori_1_3_2  ori_onehot_1_3  1
    bori_1_3_2  dyn_hull_up_1_3_2  -0.88
    bori_1_3_2  lead_x_up_1_3_2  0.44
    bori_1_3_2  lead_x_lo_1_3_2  0.66
    bori_1_3_2  lead_y_up_1_3_2  0.44
    bori_1_3_2  lead_y_lo_1_3_2  0.821051177665153
    bori_1_3_2  flow_in_1_2_2  -1
    bori_1_3_2  flow_out_1_3_2  -1
    bori_1_3_3  ori_onehot_1_3  1
    bori_1_3_3  dyn_hull_up_1_3_3  -0.88
    bori_1_3_3  lead_x_up_1_3_3  0.44
    bori_1_3_3  lead_x_lo_1_3_3  0.44
    bori_1_3_3  lead_y_up_1_3_3  0.44
    bori_1_3_3  lead_y_lo_1_3_3  0.88
    bori_1_3_3  flow_in_1_2_3  -1
    bori_1_3_3  flow_out_1_3_3  -1
    bori_1_3_4  ori_onehot_1_3  1
    bori_1_3_4  dyn_hull_up_1_3_4  -0.88
    bori_1_3_4  lead_x_up_1_3_4  0.6599999999999999
    bori_1_3_4  lead_x_lo_1_3_4  0.44
    bori_1_3_4  lead_y_up_1_3_4  0.44
    bori_1_3_4  lead_y_lo_1_3_4  0.821051177665153
    bori_1_3_4  flow_in_1_2_4  -1
    bori_1_3_4  flow_out_1_3_4  -1
    bori_1_3_5  ori_onehot_1_3  1
    bori_1_3_5  dyn_hull_up_1_3_5  -0.88
    bori_1_3_5  lead_x_up_1_3_5  0.821051177665153
    bori_1_3_5  lead_x_lo_1_3_5  0.44
    bori_1_3_5  lead_y_up_1_3_5  0.44
    bori_1_3_5  lead_y_lo_1_3_5  0.6599999999999999
    bori_1_3_5  flow_in_1_2_5  -1
    bori_1_3_5  flow_out_1_3_5  -1
    bori_1_3_6  ori_onehot_1_3  1
    bori_1_3_6  dyn_hull_up_1_3_6  -0.88
    bori_1_3_6  lead_x_up_1_3_6  0.88
    bori_1_3_6  lead_x_lo_1_3_6  0.44
    bori_1_3_6  lead_y_up_1_3_6  0.44
    bori_1_3_6  lead_y_lo_1_3_6  0.44
    bori_1_3_6  flow_in_1_2_6  -1
    bori_1_3_6  flow_out_1_3_6  -1
    bori_1_3_7  ori_onehot_1_3  1
    bori_1_3_7  dyn_hull_up_1_3_7  -0.88
    bori_1_3_7  lead_x_up_1_3_7  0.821051177665153
    bori_1_3_7  lead_x_lo_1_3_7  0.44
    bori_1_3_7  lead_y_up_1_3_7  0.6599999999999999
    bori_1_3_7  lead_y_lo_1_3_7  0.44
    bori_1_3_7  flow_in_1_2_7  -1
    bori_1_3_7  flow_out_1_3_7  -1
    bori_1_3_8  ori_onehot_1_3  1
    bori_1_3_8  dyn_hull_up_1_3_8  -0.88
    bori_1_3_8  lead_x_up_1_3_8  0.6600000000000001
    bori_1_3_8  lead_x_lo_1_3_8  0.44
    bori_1_3_8  lead_y_up_1_3_8  0.8210511776651529
    bori_1_3_8  lead_y_lo_1_3_8  0.44
    bori_1_3_8  flow_in_1_2_8  -1
    bori_1_3_8  flow_out_1_3_8  -1
    bori_1_3_9  ori_onehot_1_3  1
    bori_1_3_9  dyn_hull_up_1_3_9  -0.88
    bori_1_3_9  lead_x_up_1_3_9  0.44
    bori_1_3_9  lead_x_lo_1_3_9  0.44
    bori_1_3_9  lead_y_up_1_3_9  0.88
    bori_1_3_9  lead_y_lo_1_3_9  0.44
    bori_1_3_9  flow_in_1_2_9  -1
    bori_1_3_9  flow_out_1_3_9  -1
    bori_1_3_10  ori_onehot_1_3  1
    bori_1_3_10  dyn_hull_up_1_3_10  -0.88
    bori_1_3_10  lead_x_up_1_3_10  0.44
    bori_1_3_10  lead_x_lo_1_3_10  0.66
    bori_1_3_10  lead_y_up_1_3_10  0.821051177665153
    bori_1_3_10  lead_y_lo_1_3_10  0.44
    bori_1_3_10  flow_in_1_2_10  -1
    bori_1_3_10  flow_out_1_3_10  -1
    bori_1_3_11  ori_onehot_1_3  1
    bori_1_3_11  dyn_hull_up_1_3_11  -0.88
    bori_1_3_11  lead_x_up_1_3_11  0.44
    bori_1_3_11  lead_x_lo_1_3_11  0.8210511776651529
    bori_1_3_11  lead_y_up_1_3_11  0.6600000000000001
    bori_1_3_11  lead_y_lo_1_3_11  0.44
    bori_1_3_11  flow_in_1_2_11  -1
    bori_1_3_11  flow_out_1_3_11  -1
    bori_1_4_0  ori_onehot_1_4  1
    bori_1_4_0  dyn_hull_up_1_4_0  -0.88
    bori_1_4_0  lead_x_up_1_4_0  0.44
    bori_1_4_0  lead_x_lo_1_4_0  0.88
    bori_1_4_0  lead_y_up_1_4_0  0.44
    bori_1_4_0  lead_y_lo_1_4_0  0.44
    bori_1_4_0  flow_in_1_3_0  -1
    bori_1_4_0  flow_out_1_4_0  -1
    bori_1_4_1  ori_onehot_1_4  1
    bori_1_4_1  dyn_hull_up_1_4_1  -0.88
    bori_1_4_1  lead_x_up_1_4_1  0.44
    bori_1_4_1  lead_x_lo_1_4_1  0.821051177665153
    bori_1_4_1  lead_y_up_1_4_1  0.44
    bori_1_4_1  lead_y_lo_1_4_1  0.6599999999999999
    bori_1_4_1  flow_in_1_3_1  -1
    bori_1_4_1  flow_out_1_4_1  -1
    bori_1_4_2  ori_onehot_1_4  1
    bori_1_4_2  dyn_hull_up_1_4_2  -0.88
    bori_1_4_2  lead_x_up_1_4_2  0.44
    bori_1_4_2  lead_x_lo_1_4_2  0.66
    bori_1_4_2  lead_y_up_1_4_2  0.44
    bori_1_4_2  lead_y_lo_1_4_2  0.821051177665153
    bori_1_4_2  flow_in_1_3_2  -1
    bori_1_4_2  flow_out_1_4_2  -1
    bori_1_4_3  ori_onehot_1_4  1
    bori_1_4_3  dyn_hull_up_1_4_3  -0.88
    bori_1_4_3  lead_x_up_1_4_3  0.44
    bori_1_4_3  lead_x_lo_1_4_3  0.44
    bori_1_4_3  lead_y_up_1_4_3  0.44
    bori_1_4_3  lead_y_lo_1_4_3  0.88
    bori_1_4_3  flow_in_1_3_3  -1
    bori_1_4_3  flow_out_1_4_3  -1
    bori_1_4_4  ori_onehot_1_4  1
    bori_1_4_4  dyn_hull_up_1_4_4  -0.88
    bori_1_4_4  lead_x_up_1_4_4  0.6599999999999999
    bori_1_4_4  lead_x_lo_1_4_4  0.44
    bori_1_4_4  lead_y_up_1_4_4  0.44
    bori_1_4_4  lead_y_lo_1_4_4  0.821051177665153
    bori_1_4_4  flow_in_1_3_4  -1
    bori_1_4_4  flow_out_1_4_4  -1
    bori_1_4_5  ori_onehot_1_4  1
    bori_1_4_5  dyn_hull_up_1_4_5  -0.88
    bori_1_4_5  lead_x_up_1_4_5  0.821051177665153
    bori_1_4_5  lead_x_lo_1_4_5  0.44
    bori_1_4_5  lead_y_up_1_4_5  0.44
    bori_1_4_5  lead_y_lo_1_4_5  0.6599999999999999
    bori_1_4_5  flow_in_1_3_5  -1
    bori_1_4_5  flow_out_1_4_5  -1
    bori_1_4_6  ori_onehot_1_4  1
    bori_1_4_6  dyn_hull_up_1_4_6  -0.88
    bori_1_4_6  lead_x_up_1_4_6  0.88
    bori_1_4_6  lead_x_lo_1_4_6  0.44
    bori_1_4_6  lead_y_up_1_4_6  0.44
    bori_1_4_6  lead_y_lo_1_4_6  0.44
    bori_1_4_6  flow_in_1_3_6  -1
    bori_1_4_6  flow_out_1_4_6  -1
    bori_1_4_7  ori_onehot_1_4  1
    bori_1_4_7  dyn_hull_up_1_4_7  -0.88
    bori_1_4_7  lead_x_up_1_4_7  0.821051177665153
    bori_1_4_7  lead_x_lo_1_4_7  0.44
    bori_1_4_7  lead_y_up_1_4_7  0.6599999999999999
    bori_1_4_7  lead_y_lo_1_4_7  0.44
    bori_1_4_7  flow_in_1_3_7  -1
    bori_1_4_7  flow_out_1_4_7  -1
    bori_1_4_8  ori_onehot_1_4  1
    bori_1_4_8  dyn_hull_up_1_4_8  -0.88
    bori_1_4_8  lead_x_up_1_4_8  0.6600000000000001
    bori_1_4_8  lead_x_lo_1_4_8  0.44
    bori_1_4_8  lead_y_up_1_4_8  0.8210511776651529
    bori_1_4_8  lead_y_lo_1_4_8  0.44
    bori_1_4_8  flow_in_1_3_8  -1
    bori_1_4_8  flow_out_1_4_8  -1
    bori_1_4_9  ori_onehot_1_4  1
    bori_1_4_9  dyn_hull_up_1_4_9  -0.88
    bori_1_4_9  lead_x_up_1_4_9  0.44
    bori_1_4_9  lead_x_lo_1_4_9  0.44
    bori_1_4_9  lead_y_up_1_4_9  0.88
    bori_1_4_9  lead_y_lo_1_4_9  0.44
    bori_1_4_9  flow_in_1_3_9  -1
    bori_1_4_9  flow_out_1_4_9  -1
    bori_1_4_10  ori_onehot_1_4  1
    bori_1_4_10  dyn_hull_up_1_4_10  -0.88
    bori_1_4_10  lead_x_up_1_4_10  0.44
    bori_1_4_10  lead_x_lo_1_4_10  0.66
    bori_1_4_10  lead_y_up_1_4_10  0.821051177665153
    bori_1_4_10  lead_y_lo_1_4_10  0.44
    bori_1_4_10  flow_in_1_3_10  -1
    bori_1_4_10  flow_out_1_4_10  -1
    bori_1_4_11  ori_onehot_1_4  1
    bori_1_4_11  dyn_hull_up_1_4_11  -0.88
    bori_1_4_11  lead_x_up_1_4_11  0.44
    bori_1_4_11  lead_x_lo_1_4_11  0.8210511776651529
    bori_1_4_11  lead_y_up_1_4_11  0.6600000000000001
    bori_1_4_11  lead_y_lo_1_4_11  0.44
    bori_1_4_11  flow_in_1_3_11  -1
    bori_1_4_11  flow_out_1_4_11  -1
    bori_1_5_0  ori_onehot_1_5  1
    bori_1_5_0  dyn_hull_up_1_5_0  -0.88
    bori_1_5_0  lead_x_up_1_5_0  0.44
    bori_1_5_0  lead_x_lo_1_5_0  0.88
    bori_1_5_0  lead_y_up_1_5_0  0.44
    bori_1_5_0  lead_y_lo_1_5_0  0.44
    bori_1_5_0  flow_in_1_4_0  -1
    bori_1_5_0  flow_out_1_5_0  -1
    bori_1_5_1  ori_onehot_1_5  1
    bori_1_5_1  dyn_hull_up_1_5_1  -0.88
    bori_1_5_1  lead_x_up_1_5_1  0.44
    bori_1_5_1  lead_x_lo_1_5_1  0.821051177665153
    bori_1_5_1  lead_y_up_1_5_1  0.44
    bori_1_5_1  lead_y_lo_1_5_1  0.6599999999999999
    bori_1_5_1  flow_in_1_4_1  -1
    bori_1_5_1  flow_out_1_5_1  -1
    bori_1_5_2  ori_onehot_1_5  1
    bori_1_5_2  dyn_hull_up_1_5_2  -0.88
    bori_1_5_2  lead_x_up_1_5_2  0.44
    bori_1_5_2  lead_x_lo_1_5_2  0.66
    bori_1_5_2  lead_y_up_1_5_2  0.44
    bori_1_5_2  lead_y_lo_1_5_2  0.821051177665153
    bori_1_5_2  flow_in_1_4_2  -1
    bori_1_5_2  flow_out_1_5_2  -1
    bori_1_5_3  ori_onehot_1_5  1
    bori_1_5_3  dyn_hull_up_1_5_3  -0.88
    bori_1_5_3  lead_x_up_1_5_3  0.44
    bori_1_5_3  lead_x_lo_1_5_3  0.44
    bori_1_5_3  lead_y_up_1_5_3  0.44
    bori_1_5_3  lead_y_lo_1_5_3  0.88
    bori_1_5_3  flow_in_1_4_3  -1
    bori_1_5_3  flow_out_1_5_3  -1
    bori_1_5_4  ori_onehot_1_5  1
    bori_1_5_4  dyn_hull_up_1_5_4  -0.88
    bori_1_5_4  lead_x_up_1_5_4  0.6599999999999999
    bori_1_5_4  lead_x_lo_1_5_4  0.44
    bori_1_5_4  lead_y_up_1_5_4  0.44
    bori_1_5_4  lead_y_lo_1_5_4  0.821051177665153
    bori_1_5_4  flow_in_1_4_4  -1
    bori_1_5_4  flow_out_1_5_4  -1
    bori_1_5_5  ori_onehot_1_5  1
    bori_1_5_5  dyn_hull_up_1_5_5  -0.88
    bori_1_5_5  lead_x_up_1_5_5  0.821051177665153
    bori_1_5_5  lead_x_lo_1_5_5  0.44
    bori_1_5_5  lead_y_up_1_5_5  0.44
    bori_1_5_5  lead_y_lo_1_5_5  0.6599999999999999
    bori_1_5_5  flow_in_1_4_5  -1
    bori_1_5_5  flow_out_1_5_5  -1
    bori_1_5_6  ori_onehot_1_5  1
    bori_1_5_6  dyn_hull_up_1_5_6  -0.88
    bori_1_5_6  lead_x_up_1_5_6  0.88
    bori_1_5_6  lead_x_lo_1_5_6  0.44
    bori_1_5_6  lead_y_up_1_5_6  0.44
    bori_1_5_6  lead_y_lo_1_5_6  0.44
    bori_1_5_6  flow_in_1_4_6  -1
    bori_1_5_6  flow_out_1_5_6  -1
    bori_1_5_7  ori_onehot_1_5  1
    bori_1_5_7  dyn_hull_up_1_5_7  -0.88
    bori_1_5_7  lead_x_up_1_5_7  0.821051177665153
    bori_1_5_7  lead_x_lo_1_5_7  0.44
    bori_1_5_7  lead_y_up_1_5_7  0.6599999999999999
    bori_1_5_7  lead_y_lo_1_5_7  0.44
    bori_1_5_7  flow_in_1_4_7  -1
    bori_1_5_7  flow_out_1_5_7  -1
    bori_1_5_8  ori_onehot_1_5  1
    bori_1_5_8  dyn_hull_up_1_5_8  -0.88
    bori_1_5_8  lead_x_up_1_5_8  0.6600000000000001
    bori_1_5_8  lead_x_lo_1_5_8  0.44
    bori_1_5_8  lead_y_up_1_5_8  0.8210511776651529
    bori_1_5_8  lead_y_lo_1_5_8  0.44
    bori_1_5_8  flow_in_1_4_8  -1
    bori_1_5_8  flow_out_1_5_8  -1
    bori_1_5_9  ori_onehot_1_5  1
    bori_1_5_9  dyn_hull_up_1_5_9  -0.88
    bori_1_5_9  lead_x_up_1_5_9  0.44
    bori_1_5_9  lead_x_lo_1_5_9  0.44
    bori_1_5_9  lead_y_up_1_5_9  0.88
    bori_1_5_9  lead_y_lo_1_5_9  0.44
    bori_1_5_9  flow_in_1_4_9  -1
    bori_1_5_9  flow_out_1_5_9  -1
    bori_1_5_10  ori_onehot_1_5  1
    bori_1_5_10  dyn_hull_up_1_5_10  -0.88
    bori_1_5_10  lead_x_up_1_5_10  0.44
    bori_1_5_10  lead_x_lo_1_5_10  0.66
    bori_1_5_10  lead_y_up_1_5_10  0.821051177665153
    bori_1_5_10  lead_y_lo_1_5_10  0.44
    bori_1_5_10  flow_in_1_4_10  -1
    bori_1_5_10  flow_out_1_5_10  -1
    bori_1_5_11  ori_onehot_1_5  1
    bori_1_5_11  dyn_hull_up_1_5_11  -0.88
    bori_1_5_11  lead_x_up_1_5_11  0.44
    bori_1_5_11  lead_x_lo_1_5_11  0.8210511776651529
    bori_1_5_11  lead_y_up_1_5_11  0.6600000000000001
    bori_1_5_11  lead_y_lo_1_5_11  0.44
    bori_1_5_11  flow_in_1_4_11  -1
    bori_1_5_11  flow_out_1_5_11  -1
    bori_1_6_0  ori_onehot_1_6  1
    bori_1_6_0  dyn_hull_up_1_6_0  -0.88
    bori_1_6_0  lead_x_up_1_6_0  0.44
    bori_1_6_0  lead_x_lo_1_6_0  0.88
    bori_1_6_0  lead_y_up_1_6_0  0.44
    bori_1_6_0  lead_y_lo_1_6_0  0.44
    bori_1_6_0  flow_in_1_5_0  -1
    bori_1_6_0  flow_out_1_6_0  -1
    bori_1_6_1  ori_onehot_1_6  1
    bori_1_6_1  dyn_hull_up_1_6_1  -0.88
    bori_1_6_1  lead_x_up_1_6_1  0.44
    bori_1_6_1  lead_x_lo_1_6_1  0.821051177665153
    bori_1_6_1  lead_y_up_1_6_1  0.44
    bori_1_6_1  lead_y_lo_1_6_1  0.6599999999999999
    bori_1_6_1  flow_in_1_5_1  -1
    bori_1_6_1  flow_out_1_6_1  -1
    bori_1_6_2  ori_onehot_1_6  1
    bori_1_6_2  dyn_hull_up_1_6_2  -0.88
    bori_1_6_2  lead_x_up_1_6_2  0.44
    bori_1_6_2  lead_x_lo_1_6_2  0.66
    bori_1_6_2  lead_y_up_1_6_2  0.44
    bori_1_6_2  lead_y_lo_1_6_2  0.821051177665153
    bori_1_6_2  flow_in_1_5_2  -1
    bori_1_6_2  flow_out_1_6_2  -1
    bori_1_6_3  ori_onehot_1_6  1
    bori_1_6_3  dyn_hull_up_1_6_3  -0.88
    bori_1_6_3  lead_x_up_1_6_3  0.44
    bori_1_6_3  lead_x_lo_1_6_3  0.44
    bori_1_6_3  lead_y_up_1_6_3  0.44
    bori_1_6_3  lead_y_lo_1_6_3  0.88
    bori_1_6_3  flow_in_1_5_3  -1
    bori_1_6_3  flow_out_1_6_3  -1
    bori_1_6_4  ori_onehot_1_6  1
    bori_1_6_4  dyn_hull_up_1_6_4  -0.88
    bori_1_6_4  lead_x_up_1_6_4  0.6599999999999999
    bori_1_6_4  lead_x_lo_1_6_4  0.44
    bori_1_6_4  lead_y_up_1_6_4  0.44
    bori_1_6_4  lead_y_lo_1_6_4  0.821051177665153
    bori_1_6_4  flow_in_1_5_4  -1
    bori_1_6_4  flow_out_1_6_4  -1
    bori_1_6_5  ori_onehot_1_6  1
    bori_1_6_5  dyn_hull_up_1_6_5  -0.88
    bori_1_6_5  lead_x_up_1_6_5  0.821051177665153
    bori_1_6_5  lead_x_lo_1_6_5  0.44
    bori_1_6_5  lead_y_up_1_6_5  0.44
    bori_1_6_5  lead_y_lo_1_6_5  0.6599999999999999
    bori_1_6_5  flow_in_1_5_5  -1
    bori_1_6_5  flow_out_1_6_5  -1
    bori_1_6_6  ori_onehot_1_6  1
    bori_1_6_6  dyn_hull_up_1_6_6  -0.88
    bori_1_6_6  lead_x_up_1_6_6  0.88
    bori_1_6_6  lead_x_lo_1_6_6  0.44
    bori_1_6_6  lead_y_up_1_6_6  0.44
    bori_1_6_6  lead_y_lo_1_6_6  0.44
    bori_1_6_6  flow_in_1_5_6  -1
    bori_1_6_6  flow_out_1_6_6  -1
    bori_1_6_7  ori_onehot_1_6  1
    bori_1_6_7  dyn_hull_up_1_6_7  -0.88
    bori_1_6_7  lead_x_up_1_6_7  0.821051177665153
    bori_1_6_7  lead_x_lo_1_6_7  0.44
    bori_1_6_7  lead_y_up_1_6_7  0.6599999999999999
    bori_1_6_7  lead_y_lo_1_6_7  0.44
    bori_1_6_7  flow_in_1_5_7  -1
    bori_1_6_7  flow_out_1_6_7  -1
    bori_1_6_8  ori_onehot_1_6  1
    bori_1_6_8  dyn_hull_up_1_6_8  -0.88
    bori_1_6_8  lead_x_up_1_6_8  0.6600000000000001
    bori_1_6_8  lead_x_lo_1_6_8  0.44
    bori_1_6_8  lead_y_up_1_6_8  0.8210511776651529
    bori_1_6_8  lead_y_lo_1_6_8  0.44
    bori_1_6_8  flow_in_1_5_8  -1
    bori_1_6_8  flow_out_1_6_8  -1
    bori_1_6_9  ori_onehot_1_6  1
    bori_1_6_9  dyn_hull_up_1_6_9  -0.88
    bori_1_6_9  lead_x_up_1_6_9  0.44
    bori_1_6_9  lead_x_lo_1_6_9  0.44
    bori_1_6_9  lead_y_up_1_6_9  0.88
    bori_1_6_9  lead_y_lo_1_6_9  0.44
    bori_1_6_9  flow_in_1_5_9  -1
    bori_1_6_9  flow_out_1_6_9  -1
    bori_1_6_10  ori_onehot_1_6  1
    bori_1_6_10  dyn_hull_up_1_6_10  -0.88
    bori_1_6_10  lead_x_up_1_6_10  0.44
    bori_1_6_10  lead_x_lo_1_6_10  0.66
    bori_1_6_10  lead_y_up_1_6_10  0.821051177665153
    bori_1_6_10  lead_y_lo_1_6_10  0.44
    bori_1_6_10  flow_in_1_5_10  -1
    bori_1_6_10  flow_out_1_6_10  -1
    bori_1_6_11  ori_onehot_1_6  1
    bori_1_6_11  dyn_hull_up_1_6_11  -0.88
    bori_1_6_11  lead_x_up_1_6_11  0.44
    bori_1_6_11  lead_x_lo_1_6_11  0.8210511776651529
    bori_1_6_11  lead_y_up_1_6_11  0.6600000000000001
    bori_1_6_11  lead_y_lo_1_6_11  0.44
    bori_1_6_11  flow_in_1_5_11  -1
    bori_1_6_11  flow_out_1_6_11  -1
    bori_1_7_0  ori_onehot_1_7  1
    bori_1_7_0  dyn_hull_up_1_7_0  -0.88
    bori_1_7_0  lead_x_up_1_7_0  0.44
    bori_1_7_0  lead_x_lo_1_7_0  0.88
    bori_1_7_0  lead_y_up_1_7_0  0.44
    bori_1_7_0  lead_y_lo_1_7_0  0.44
    bori_1_7_0  flow_in_1_6_0  -1
    bori_1_7_0  flow_out_1_7_0  -1
    bori_1_7_1  ori_onehot_1_7  1
    bori_1_7_1  dyn_hull_up_1_7_1  -0.88
    bori_1_7_1  lead_x_up_1_7_1  0.44
    bori_1_7_1  lead_x_lo_1_7_1  0.821051177665153
    bori_1_7_1  lead_y_up_1_7_1  0.44
    bori_1_7_1  lead_y_lo_1_7_1  0.6599999999999999
    bori_1_7_1  flow_in_1_6_1  -1
    bori_1_7_1  flow_out_1_7_1  -1
    bori_1_7_2  ori_onehot_1_7  1
    bori_1_7_2  dyn_hull_up_1_7_2  -0.88
    bori_1_7_2  lead_x_up_1_7_2  0.44
    bori_1_7_2  lead_x_lo_1_7_2  0.66
    bori_1_7_2  lead_y_up_1_7_2  0.44
    bori_1_7_2  lead_y_lo_1_7_2  0.821051177665153
    bori_1_7_2  flow_in_1_6_2  -1
    bori_1_7_2  flow_out_1_7_2  -1
    bori_1_7_3  ori_onehot_1_7  1
    bori_1_7_3  dyn_hull_up_1_7_3  -0.88
    bori_1_7_3  lead_x_up_1_7_3  0.44
    bori_1_7_3  lead_x_lo_1_7_3  0.44
    bori_1_7_3  lead_y_up_1_7_3  0.44
    bori_1_7_3  lead_y_lo_1_7_3  0.88
    bori_1_7_3  flow_in_1_6_3  -1
    bori_1_7_3  flow_out_1_7_3  -1
    bori_1_7_4  ori_onehot_1_7  1
    bori_1_7_4  dyn_hull_up_1_7_4  -0.88
    bori_1_7_4  lead_x_up_1_7_4  0.6599999999999999
    bori_1_7_4  lead_x_lo_1_7_4  0.44
    bori_1_7_4  lead_y_up_1_7_4  0.44
    bori_1_7_4  lead_y_lo_1_7_4  0.821051177665153
    bori_1_7_4  flow_in_1_6_4  -1
    bori_1_7_4  flow_out_1_7_4  -1
    bori_1_7_5  ori_onehot_1_7  1
    bori_1_7_5  dyn_hull_up_1_7_5  -0.88
    bori_1_7_5  lead_x_up_1_7_5  0.821051177665153
    bori_1_7_5  lead_x_lo_1_7_5  0.44
    bori_1_7_5  lead_y_up_1_7_5  0.44
    bori_1_7_5  lead_y_lo_1_7_5  0.6599999999999999
    bori_1_7_5  flow_in_1_6_5  -1
    bori_1_7_5  flow_out_1_7_5  -1
    bori_1_7_6  ori_onehot_1_7  1
    bori_1_7_6  dyn_hull_up_1_7_6  -0.88
    bori_1_7_6  lead_x_up_1_7_6  0.88
    bori_1_7_6  lead_x_lo_1_7_6  0.44
    bori_1_7_6  lead_y_up_1_7_6  0.44
    bori_1_7_6  lead_y_lo_1_7_6  0.44
    bori_1_7_6  flow_in_1_6_6  -1
    bori_1_7_6  flow_out_1_7_6  -1
    bori_1_7_7  ori_onehot_1_7  1
    bori_1_7_7  dyn_hull_up_1_7_7  -0.88
    bori_1_7_7  lead_x_up_1_7_7  0.821051177665153
    bori_1_7_7  lead_x_lo_1_7_7  0.44
    bori_1_7_7  lead_y_up_1_7_7  0.6599999999999999
    bori_1_7_7  lead_y_lo_1_7_7  0.44
    bori_1_7_7  flow_in_1_6_7  -1
    bori_1_7_7  flow_out_1_7_7  -1
    bori_1_7_8  ori_onehot_1_7  1
    bori_1_7_8  dyn_hull_up_1_7_8  -0.88
    bori_1_7_8  lead_x_up_1_7_8  0.6600000000000001
    bori_1_7_8  lead_x_lo_1_7_8  0.44
    bori_1_7_8  lead_y_up_1_7_8  0.8210511776651529
    bori_1_7_8  lead_y_lo_1_7_8  0.44
    bori_1_7_8  flow_in_1_6_8  -1
    bori_1_7_8  flow_out_1_7_8  -1
    bori_1_7_9  ori_onehot_1_7  1
    bori_1_7_9  dyn_hull_up_1_7_9  -0.88
    bori_1_7_9  lead_x_up_1_7_9  0.44
    bori_1_7_9  lead_x_lo_1_7_9  0.44
    bori_1_7_9  lead_y_up_1_7_9  0.88
    bori_1_7_9  lead_y_lo_1_7_9  0.44
    bori_1_7_9  flow_in_1_6_9  -1
    bori_1_7_9  flow_out_1_7_9  -1
    bori_1_7_10  ori_onehot_1_7  1
    bori_1_7_10  dyn_hull_up_1_7_10  -0.88
    bori_1_7_10  lead_x_up_1_7_10  0.44
    bori_1_7_10  lead_x_lo_1_7_10  0.66
    bori_1_7_10  lead_y_up_1_7_10  0.821051177665153
    bori_1_7_10  lead_y_lo_1_7_10  0.44
    bori_1_7_10  flow_in_1_6_10  -1
    bori_1_7_10  flow_out_1_7_10  -1
    bori_1_7_11  ori_onehot_1_7  1
    bori_1_7_11  dyn_hull_up_1_7_11  -0.88
    bori_1_7_11  lead_x_up_1_7_11  0.44
    bori_1_7_11  lead_x_lo_1_7_11  0.8210511776651529
    bori_1_7_11  lead_y_up_1_7_11  0.6600000000000001
    bori_1_7_11  lead_y_lo_1_7_11  0.44
    bori_1_7_11  flow_in_1_6_11  -1
    bori_1_7_11  flow_out_1_7_11  -1
    bori_1_8_0  ori_onehot_1_8  1
    bori_1_8_0  dyn_hull_up_1_8_0  -0.88
    bori_1_8_0  lead_x_up_1_8_0  0.44
    bori_1_8_0  lead_x_lo_1_8_0  0.88
    bori_1_8_0  lead_y_up_1_8_0  0.44
    bori_1_8_0  lead_y_lo_1_8_0  0.44
    bori_1_8_0  flow_in_1_7_0  -1
    bori_1_8_0  flow_out_1_8_0  -1
    bori_1_8_1  ori_onehot_1_8  1
    bori_1_8_1  dyn_hull_up_1_8_1  -0.88
    bori_1_8_1  lead_x_up_1_8_1  0.44
    bori_1_8_1  lead_x_lo_1_8_1  0.821051177665153
    bori_1_8_1  lead_y_up_1_8_1  0.44
    bori_1_8_1  lead_y_lo_1_8_1  0.6599999999999999
    bori_1_8_1  flow_in_1_7_1  -1
    bori_1_8_1  flow_out_1_8_1  -1
    bori_1_8_2  ori_onehot_1_8  1
    bori_1_8_2  dyn_hull_up_1_8_2  -0.88
    bori_1_8_2  lead_x_up_1_8_2  0.44
    bori_1_8_2  lead_x_lo_1_8_2  0.66
    bori_1_8_2  lead_y_up_1_8_2  0.44
    bori_1_8_2  lead_y_lo_1_8_2  0.821051177665153
    bori_1_8_2  flow_in_1_7_2  -1
    bori_1_8_2  flow_out_1_8_2  -1
    bori_1_8_3  ori_onehot_1_8  1
    bori_1_8_3  dyn_hull_up_1_8_3  -0.88
    bori_1_8_3  lead_x_up_1_8_3  0.44
    bori_1_8_3  lead_x_lo_1_8_3  0.44
    bori_1_8_3  lead_y_up_1_8_3  0.44
    bori_1_8_3  lead_y_lo_1_8_3  0.88
    bori_1_8_3  flow_in_1_7_3  -1
    bori_1_8_3  flow_out_1_8_3  -1
    bori_1_8_4  ori_onehot_1_8  1
    bori_1_8_4  dyn_hull_up_1_8_4  -0.88
    bori_1_8_4  lead_x_up_1_8_4  0.6599999999999999
    bori_1_8_4  lead_x_lo_1_8_4  0.44
    bori_1_8_4  lead_y_up_1_8_4  0.44
    bori_1_8_4  lead_y_lo_1_8_4  0.821051177665153
    bori_1_8_4  flow_in_1_7_4  -1
    bori_1_8_4  flow_out_1_8_4  -1
    bori_1_8_5  ori_onehot_1_8  1
    bori_1_8_5  dyn_hull_up_1_8_5  -0.88
    bori_1_8_5  lead_x_up_1_8_5  0.821051177665153
    bori_1_8_5  lead_x_lo_1_8_5  0.44
    bori_1_8_5  lead_y_up_1_8_5  0.44
    bori_1_8_5  lead_y_lo_1_8_5  0.6599999999999999
    bori_1_8_5  flow_in_1_7_5  -1
    bori_1_8_5  flow_out_1_8_5  -1
    bori_1_8_6  ori_onehot_1_8  1
    bori_1_8_6  dyn_hull_up_1_8_6  -0.88
    bori_1_8_6  lead_x_up_1_8_6  0.88
    bori_1_8_6  lead_x_lo_1_8_6  0.44
    bori_1_8_6  lead_y_up_1_8_6  0.44
    bori_1_8_6  lead_y_lo_1_8_6  0.44
    bori_1_8_6  flow_in_1_7_6  -1
    bori_1_8_6  flow_out_1_8_6  -1
    bori_1_8_7  ori_onehot_1_8  1
    bori_1_8_7  dyn_hull_up_1_8_7  -0.88
    bori_1_8_7  lead_x_up_1_8_7  0.821051177665153
    bori_1_8_7  lead_x_lo_1_8_7  0.44
    bori_1_8_7  lead_y_up_1_8_7  0.6599999999999999
    bori_1_8_7  lead_y_lo_1_8_7  0.44
    bori_1_8_7  flow_in_1_7_7  -1
    bori_1_8_7  flow_out_1_8_7  -1
    bori_1_8_8  ori_onehot_1_8  1
    bori_1_8_8  dyn_hull_up_1_8_8  -0.88
    bori_1_8_8  lead_x_up_1_8_8  0.6600000000000001
    bori_1_8_8  lead_x_lo_1_8_8  0.44
    bori_1_8_8  lead_y_up_1_8_8  0.8210511776651529
    bori_1_8_8  lead_y_lo_1_8_8  0.44
    bori_1_8_8  flow_in_1_7_8  -1
    bori_1_8_8  flow_out_1_8_8  -1
    bori_1_8_9  ori_onehot_1_8  1
    bori_1_8_9  dyn_hull_up_1_8_9  -0.88
    bori_1_8_9  lead_x_up_1_8_9  0.44
    bori_1_8_9  lead_x_lo_1_8_9  0.44
    bori_1_8_9  lead_y_up_1_8_9  0.88
    bori_1_8_9  lead_y_lo_1_8_9  0.44
    bori_1_8_9  flow_in_1_7_9  -1
    bori_1_8_9  flow_out_1_8_9  -1
    bori_1_8_10  ori_onehot_1_8  1
    bori_1_8_10  dyn_hull_up_1_8_10  -0.88
    bori_1_8_10  lead_x_up_1_8_10  0.44
    bori_1_8_10  lead_x_lo_1_8_10  0.66
    bori_1_8_10  lead_y_up_1_8_10  0.821051177665153
    bori_1_8_10  lead_y_lo_1_8_10  0.44
    bori_1_8_10  flow_in_1_7_10  -1
    bori_1_8_10  flow_out_1_8_10  -1
    bori_1_8_11  ori_onehot_1_8  1
    bori_1_8_11  dyn_hull_up_1_8_11  -0.88
    bori_1_8_11  lead_x_up_1_8_11  0.44
    bori_1_8_11  lead_x_lo_1_8_11  0.8210511776651529
    bori_1_8_11  lead_y_up_1_8_11  0.6600000000000001
    bori_1_8_11  lead_y_lo_1_8_11  0.44
    bori_1_8_11  flow_in_1_7_11  -1
    bori_1_8_11  flow_out_1_8_11  -1
    bori_1_9_0  ori_onehot_1_9  1
    bori_1_9_0  dyn_hull_up_1_9_0  -0.88
    bori_1_9_0  lead_x_up_1_9_0  0.44
    bori_1_9_0  lead_x_lo_1_9_0  0.88
    bori_1_9_0  lead_y_up_1_9_0  0.44
    bori_1_9_0  lead_y_lo_1_9_0  0.44
    bori_1_9_0  flow_in_1_8_0  -1
    bori_1_9_0  flow_out_1_9_0  -1
    bori_1_9_1  ori_onehot_1_9  1
    bori_1_9_1  dyn_hull_up_1_9_1  -0.88
    bori_1_9_1  lead_x_up_1_9_1  0.44
    bori_1_9_1  lead_x_lo_1_9_1  0.821051177665153
    bori_1_9_1  lead_y_up_1_9_1  0.44
    bori_1_9_1  lead_y_lo_1_9_1  0.6599999999999999
    bori_1_9_1  flow_in_1_8_1  -1
    bori_1_9_1  flow_out_1_9_1  -1
    bori_1_9_2  ori_onehot_1_9  1
    bori_1_9_2  dyn_hull_up_1_9_2  -0.88
    bori_1_9_2  lead_x_up_1_9_2  0.44
    bori_1_9_2  lead_x_lo_1_9_2  0.66
    bori_1_9_2  lead_y_up_1_9_2  0.44
    bori_1_9_2  lead_y_lo_1_9_2  0.821051177665153
    bori_1_9_2  flow_in_1_8_2  -1
    bori_1_9_2  flow_out_1_9_2  -1
    bori_1_9_3  ori_onehot_1_9  1
    bori_1_9_3  dyn_hull_up_1_9_3  -0.88
    bori_1_9_3  lead_x_up_1_9_3  0.44
    bori_1_9_3  lead_x_lo_1_9_3  0.44
    bori_1_9_3  lead_y_up_1_9_3  0.44
    bori_1_9_3  lead_y_lo_1_9_3  0.88
    bori_1_9_3  flow_in_1_8_3  -1
    bori_1_9_3  flow_out_1_9_3  -1
    bori_1_9_4  ori_onehot_1_9  1
    bori_1_9_4  dyn_hull_up_1_9_4  -0.88
    bori_1_9_4  lead_x_up_1_9_4  0.6599999999999999
    bori_1_9_4  lead_x_lo_1_9_4  0.44
    bori_1_9_4  lead_y_up_1_9_4  0.44
    bori_1_9_4  lead_y_lo_1_9_4  0.821051177665153
    bori_1_9_4  flow_in_1_8_4  -1
    bori_1_9_4  flow_out_1_9_4  -1
    bori_1_9_5  ori_onehot_1_9  1
    bori_1_9_5  dyn_hull_up_1_9_5  -0.88
    bori_1_9_5  lead_x_up_1_9_5  0.821051177665153
    bori_1_9_5  lead_x_lo_1_9_5  0.44
    bori_1_9_5  lead_y_up_1_9_5  0.44
    bori_1_9_5  lead_y_lo_1_9_5  0.6599999999999999
    bori_1_9_5  flow_in_1_8_5  -1
    bori_1_9_5  flow_out_1_9_5  -1
    bori_1_9_6  ori_onehot_1_9  1
    bori_1_9_6  dyn_hull_up_1_9_6  -0.88
    bori_1_9_6  lead_x_up_1_9_6  0.88
    bori_1_9_6  lead_x_lo_1_9_6  0.44
    bori_1_9_6  lead_y_up_1_9_6  0.44
    bori_1_9_6  lead_y_lo_1_9_6  0.44
    bori_1_9_6  flow_in_1_8_6  -1
    bori_1_9_6  flow_out_1_9_6  -1
    bori_1_9_7  ori_onehot_1_9  1
    bori_1_9_7  dyn_hull_up_1_9_7  -0.88
    bori_1_9_7  lead_x_up_1_9_7  0.821051177665153
    bori_1_9_7  lead_x_lo_1_9_7  0.44
    bori_1_9_7  lead_y_up_1_9_7  0.6599999999999999
    bori_1_9_7  lead_y_lo_1_9_7  0.44
    bori_1_9_7  flow_in_1_8_7  -1
    bori_1_9_7  flow_out_1_9_7  -1
    bori_1_9_8  ori_onehot_1_9  1
    bori_1_9_8  dyn_hull_up_1_9_8  -0.88
    bori_1_9_8  lead_x_up_1_9_8  0.6600000000000001
    bori_1_9_8  lead_x_lo_1_9_8  0.44
    bori_1_9_8  lead_y_up_1_9_8  0.8210511776651529
    bori_1_9_8  lead_y_lo_1_9_8  0.44
    bori_1_9_8  flow_in_1_8_8  -1
    bori_1_9_8  flow_out_1_9_8  -1
    bori_1_9_9  ori_onehot_1_9  1
    bori_1_9_9  dyn_hull_up_1_9_9  -0.88
    bori_1_9_9  lead_x_up_1_9_9  0.44
    bori_1_9_9  lead_x_lo_1_9_9  0.44
    bori_1_9_9  lead_y_up_1_9_9  0.88
    bori_1_9_9  lead_y_lo_1_9_9  0.44
    bori_1_9_9  flow_in_1_8_9  -1
    bori_1_9_9  flow_out_1_9_9  -1
    bori_1_9_10  ori_onehot_1_9  1
    bori_1_9_10  dyn_hull_up_1_9_10  -0.88
    bori_1_9_10  lead_x_up_1_9_10  0.44
    bori_1_9_10  lead_x_lo_1_9_10  0.66
    bori_1_9_10  lead_y_up_1_9_10  0.821051177665153
    bori_1_9_10  lead_y_lo_1_9_10  0.44
    bori_1_9_10  flow_in_1_8_10  -1
    bori_1_9_10  flow_out_1_9_10  -1
    bori_1_9_11  ori_onehot_1_9  1
    bori_1_9_11  dyn_hull_up_1_9_11  -0.88
    bori_1_9_11  lead_x_up_1_9_11  0.44
    bori_1_9_11  lead_x_lo_1_9_11  0.8210511776651529
    bori_1_9_11  lead_y_up_1_9_11  0.6600000000000001
    bori_1_9_11  lead_y_lo_1_9_11  0.44
    bori_1_9_11  flow_in_1_8_11  -1
    bori_1_9_11  flow_out_1_9_11  -1
    bori_1_10_0  ori_onehot_1_10  1
    bori_1_10_0  dyn_hull_up_1_10_0  -0.88
    bori_1_10_0  lead_x_up_1_10_0  0.44
    bori_1_10_0  lead_x_lo_1_10_0  0.88
    bori_1_10_0  lead_y_up_1_10_0  0.44
    bori_1_10_0  lead_y_lo_1_10_0  0.44
    bori_1_10_0  flow_in_1_9_0  -1
    bori_1_10_0  flow_out_1_10_0  -1
    bori_1_10_1  ori_onehot_1_10  1
    bori_1_10_1  dyn_hull_up_1_10_1  -0.88
    bori_1_10_1  lead_x_up_1_10_1  0.44
    bori_1_10_1  lead_x_lo_1_10_1  0.821051177665153
    bori_1_10_1  lead_y_up_1_10_1  0.44
    bori_1_10_1  lead_y_lo_1_10_1  0.6599999999999999
    bori_1_10_1  flow_in_1_9_1  -1
    bori_1_10_1  flow_out_1_10_1  -1
    bori_1_10_2  ori_onehot_1_10  1
    bori_1_10_2  dyn_hull_up_1_10_2  -0.88
    bori_1_10_2  lead_x_up_1_10_2  0.44
    bori_1_10_2  lead_x_lo_1_10_2  0.66
    bori_1_10_2  lead_y_up_1_10_2  0.44
    bori_1_10_2  lead_y_lo_1_10_2  0.821051177665153
    bori_1_10_2  flow_in_1_9_2  -1
    bori_1_10_2  flow_out_1_10_2  -1
    bori_1_10_3  ori_onehot_1_10  1
    bori_1_10_3  dyn_hull_up_1_10_3  -0.88
    bori_1_10_3  lead_x_up_1_10_3  0.44
    bori_1_10_3  lead_x_lo_1_10_3  0.44
    bori_1_10_3  lead_y_up_1_10_3  0.44
    bori_1_10_3  lead_y_lo_1_10_3  0.88
    bori_1_10_3  flow_in_1_9_3  -1
    bori_1_10_3  flow_out_1_10_3  -1
    bori_1_10_4  ori_onehot_1_10  1
    bori_1_10_4  dyn_hull_up_1_10_4  -0.88
    bori_1_10_4  lead_x_up_1_10_4  0.6599999999999999
    bori_1_10_4  lead_x_lo_1_10_4  0.44
    bori_1_10_4  lead_y_up_1_10_4  0.44
    bori_1_10_4  lead_y_lo_1_10_4  0.821051177665153
    bori_1_10_4  flow_in_1_9_4  -1
    bori_1_10_4  flow_out_1_10_4  -1
    bori_1_10_5  ori_onehot_1_10  1
    bori_1_10_5  dyn_hull_up_1_10_5  -0.88
    bori_1_10_5  lead_x_up_1_10_5  0.821051177665153
    bori_1_10_5  lead_x_lo_1_10_5  0.44
    bori_1_10_5  lead_y_up_1_10_5  0.44
    bori_1_10_5  lead_y_lo_1_10_5  0.6599999999999999
    bori_1_10_5  flow_in_1_9_5  -1
    bori_1_10_5  flow_out_1_10_5  -1
    bori_1_10_6  ori_onehot_1_10  1
    bori_1_10_6  dyn_hull_up_1_10_6  -0.88
    bori_1_10_6  lead_x_up_1_10_6  0.88
    bori_1_10_6  lead_x_lo_1_10_6  0.44
    bori_1_10_6  lead_y_up_1_10_6  0.44
    bori_1_10_6  lead_y_lo_1_10_6  0.44
    bori_1_10_6  flow_in_1_9_6  -1
    bori_1_10_6  flow_out_1_10_6  -1
    bori_1_10_7  ori_onehot_1_10  1
    bori_1_10_7  dyn_hull_up_1_10_7  -0.88
    bori_1_10_7  lead_x_up_1_10_7  0.821051177665153
    bori_1_10_7  lead_x_lo_1_10_7  0.44
    bori_1_10_7  lead_y_up_1_10_7  0.6599999999999999
    bori_1_10_7  lead_y_lo_1_10_7  0.44
    bori_1_10_7  flow_in_1_9_7  -1
    bori_1_10_7  flow_out_1_10_7  -1
    bori_1_10_8  ori_onehot_1_10  1
    bori_1_10_8  dyn_hull_up_1_10_8  -0.88
    bori_1_10_8  lead_x_up_1_10_8  0.6600000000000001
    bori_1_10_8  lead_x_lo_1_10_8  0.44
    bori_1_10_8  lead_y_up_1_10_8  0.8210511776651529
    bori_1_10_8  lead_y_lo_1_10_8  0.44
    bori_1_10_8  flow_in_1_9_8  -1
    bori_1_10_8  flow_out_1_10_8  -1
    bori_1_10_9  ori_onehot_1_10  1
    bori_1_10_9  dyn_hull_up_1_10_9  -0.88
    bori_1_10_9  lead_x_up_1_10_9  0.44
    bori_1_10_9  lead_x_lo_1_10_9  0.44
    bori_1_10_9  lead_y_up_1_10_9  0.88
    bori_1_10_9  lead_y_lo_1_10_9  0.44
    bori_1_10_9  flow_in_1_9_9  -1
    bori_1_10_9  flow_out_1_10_9  -1
    bori_1_10_10  ori_onehot_1_10  1
    bori_1_10_10  dyn_hull_up_1_10_10  -0.88
    bori_1_10_10  lead_x_up_1_10_10  0.44
    bori_1_10_10  lead_x_lo_1_10_10  0.66
    bori_1_10_10  lead_y_up_1_10_10  0.821051177665153
    bori_1_10_10  lead_y_lo_1_10_10  0.44
    bori_1_10_10  flow_in_1_9_10  -1
    bori_1_10_10  flow_out_1_10_10  -1
    bori_1_10_11  ori_onehot_1_10  1
    bori_1_10_11  dyn_hull_up_1_10_11  -0.88
    bori_1_10_11  lead_x_up_1_10_11  0.44
    bori_1_10_11  lead_x_lo_1_10_11  0.8210511776651529
    bori_1_10_11  lead_y_up_1_10_11  0.6600000000000001
    bori_1_10_11  lead_y_lo_1_10_11  0.44
    bori_1_10_11  flow_in_1_9_11  -1
    bori_1_10_11  flow_out_1_10_11  -1
    bori_1_11_0  ori_onehot_1_11  1
    bori_1_11_0  dyn_hull_up_1_11_0  -0.88
    bori_1_11_0  lead_x_up_1_11_0  0.44
    bori_1_11_0  lead_x_lo_1_11_0  0.88
    bori_1_11_0  lead_y_up_1_11_0  0.44
    bori_1_11_0  lead_y_lo_1_11_0  0.44
    bori_1_11_0  flow_in_1_10_0  -1
    bori_1_11_0  flow_out_1_11_0  -1
    bori_1_11_1  ori_onehot_1_11  1
    bori_1_11_1  dyn_hull_up_1_11_1  -0.88
    bori_1_11_1  lead_x_up_1_11_1  0.44
    bori_1_11_1  lead_x_lo_1_11_1  0.821051177665153
    bori_1_11_1  lead_y_up_1_11_1  0.44
    bori_1_11_1  lead_y_lo_1_11_1  0.6599999999999999
    bori_1_11_1  flow_in_1_10_1  -1
    bori_1_11_1  flow_out_1_11_1  -1
    bori_1_11_2  ori_onehot_1_11  1
    bori_1_11_2  dyn_hull_up_1_11_2  -0.88
    bori_1_11_2  lead_x_up_1_11_2  0.44
    bori_1_11_2  lead_x_lo_1_11_2  0.66
    bori_1_11_2  lead_y_up_1_11_2  0.44
    bori_1_11_2  lead_y_lo_1_11_2  0.821051177665153
    bori_1_11_2  flow_in_1_10_2  -1
    bori_1_11_2  flow_out_1_11_2  -1
    bori_1_11_3  ori_onehot_1_11  1
    bori_1_11_3  dyn_hull_up_1_11_3  -0.88
    bori_1_11_3  lead_x_up_1_11_3  0.44
    bori_1_11_3  lead_x_lo_1_11_3  0.44
    bori_1_11_3  lead_y_up_1_11_3  0.44
    bori_1_11_3  lead_y_lo_1_11_3  0.88
    bori_1_11_3  flow_in_1_10_3  -1
    bori_1_11_3  flow_out_1_11_3  -1
    bori_1_11_4  ori_onehot_1_11  1
    bori_1_11_4  dyn_hull_up_1_11_4  -0.88
    bori_1_11_4  lead_x_up_1_11_4  0.6599999999999999
    bori_1_11_4  lead_x_lo_1_11_4  0.44
    bori_1_11_4  lead_y_up_1_11_4  0.44
    bori_1_11_4  lead_y_lo_1_11_4  0.821051177665153
    bori_1_11_4  flow_in_1_10_4  -1
    bori_1_11_4  flow_out_1_11_4  -1
    bori_1_11_5  ori_onehot_1_11  1
    bori_1_11_5  dyn_hull_up_1_11_5  -0.88
    bori_1_11_5  lead_x_up_1_11_5  0.821051177665153
    bori_1_11_5  lead_x_lo_1_11_5  0.44
    bori_1_11_5  lead_y_up_1_11_5  0.44
    bori_1_11_5  lead_y_lo_1_11_5  0.6599999999999999
    bori_1_11_5  flow_in_1_10_5  -1
    bori_1_11_5  flow_out_1_11_5  -1
    bori_1_11_6  ori_onehot_1_11  1
    bori_1_11_6  dyn_hull_up_1_11_6  -0.88
    bori_1_11_6  lead_x_up_1_11_6  0.88
    bori_1_11_6  lead_x_lo_1_11_6  0.44
    bori_1_11_6  lead_y_up_1_11_6  0.44
    bori_1_11_6  lead_y_lo_1_11_6  0.44
    bori_1_11_6  flow_in_1_10_6  -1
    bori_1_11_6  flow_out_1_11_6  -1
    bori_1_11_7  ori_onehot_1_11  1
    bori_1_11_7  dyn_hull_up_1_11_7  -0.88
    bori_1_11_7  lead_x_up_1_11_7  0.821051177665153
    bori_1_11_7  lead_x_lo_1_11_7  0.44
    bori_1_11_7  lead_y_up_1_11_7  0.6599999999999999
    bori_1_11_7  lead_y_lo_1_11_7  0.44
    bori_1_11_7  flow_in_1_10_7  -1
    bori_1_11_7  flow_out_1_11_7  -1
    bori_1_11_8  ori_onehot_1_11  1
    bori_1_11_8  dyn_hull_up_1_11_8  -0.88
    bori_1_11_8  lead_x_up_1_11_8  0.6600000000000001
    bori_1_11_8  lead_x_lo_1_11_8  0.44
    bori_1_11_8  lead_y_up_1_11_8  0.8210511776651529
    bori_1_11_8  lead_y_lo_1_11_8  0.44
    bori_1_11_8  flow_in_1_10_8  -1
    bori_1_11_8  flow_out_1_11_8  -1
    bori_1_11_9  ori_onehot_1_11  1
    bori_1_11_9  dyn_hull_up_1_11_9  -0.88
    bori_1_11_9  lead_x_up_1_11_9  0.44
    bori_1_11_9  lead_x_lo_1_11_9  0.44
    bori_1_11_9  lead_y_up_1_11_9  0.88
    bori_1_11_9  lead_y_lo_1_11_9  0.44
    bori_1_11_9  flow_in_1_10_9  -1
    bori_1_11_9  flow_out_1_11_9  -1
    bori_1_11_10  ori_onehot_1_11  1
    bori_1_11_10  dyn_hull_up_1_11_10  -0.88
    bori_1_11_10  lead_x_up_1_11_10  0.44
    bori_1_11_10  lead_x_lo_1_11_10  0.66
    bori_1_11_10  lead_y_up_1_11_10  0.821051177665153
    bori_1_11_10  lead_y_lo_1_11_10  0.44
    bori_1_11_10  flow_in_1_10_10  -1
    bori_1_11_10  flow_out_1_11_10  -1
    bori_1_11_11  ori_onehot_1_11  1
    bori_1_11_11  dyn_hull_up_1_11_11  -0.88
    bori_1_11_11  lead_x_up_1_11_11  0.44
    bori_1_11_11  lead_x_lo_1_11_11  0.8210511776651529
    bori_1_11_11  lead_y_up_1_11_11  0.6600000000000001
    bori_1_11_11  lead_y_lo_1_11_11  0.44
    bori_1_11_11  flow_in_1_10_11  -1
    bori_1_11_11  flow_out_1_11_11  -1
    bori_1_12_0  ori_onehot_1_12  1
    bori_1_12_0  flow_in_1_11_0  -1
    bori_1_12_1  ori_onehot_1_12  1
    bori_1_12_1  flow_in_1_11_1  -1
    bori_1_12_2  ori_onehot_1_12  1
    bori_1_12_2  flow_in_1_11_2  -1
    bori_1_12_3  ori_onehot_1_12  1
    bori_1_12_3  flow_in_1_11_3  -1
    bori_1_12_4  ori_onehot_1_12  1
    bori_1_12_4  flow_in_1_11_4  -1
    bori_1_12_5  ori_onehot_1_12  1
    bori_1_12_5  flow_in_1_11_5  -1
    bori_1_12_6  ori_onehot_1_12  1
    bori_1_12_6  flow_in_1_11_6  -1
    bori_1_12_7  ori_onehot_1_12  1
    bori_1_12_7  flow_in_1_11_7  -1
    bori_1_12_8  ori_onehot_1_12  1
    bori_1_12_8  flow_in_1_11_8  -1
    bori_1_12_9  ori_onehot_1_12  1
    bori_1_12_9  flow_in_1_11_9  -1
    bori_1_12_10  ori_onehot_1_12  1
    bori_1_12_10  flow_in_1_11_10  -1
    bori_1_12_11  ori_onehot_1_12  1
    bori_1_12_11  flow_in_1_11_11  -1
    MARKER0003  'MARKER'  'INTEND'
    a_1_0     sigma_def_1_0  -8
    a_1_0     speed_update_1_0  -4
    a_1_0     aabs_p_1_0  -1
    a_1_0     aabs_n_1_0  1
    sigma_1_0  sigma_def_1_0  1
    sigma_1_0  dyn_hull_sigma_1_0  -1
    dx_1_0    dx_def_1_0  1
    dx_1_0    dyn_hull_x_1_0  -1
    dy_1_0    dy_def_1_0  1
    dy_1_0    dyn_hull_y_1_0  -1
    sigma_1_0_7  dyn_hull_up_1_0_7  1
    sigma_1_0_7  dyn_hull_sigma_1_0  1
    sigma_1_0_7  dyn_hull_x_1_0  -0.8660254037844388
    sigma_1_0_7  dyn_hull_y_1_0  -0.4999999999999997
    a_1_1     sigma_def_1_1  -8
    a_1_1     speed_update_1_1  -4
    a_1_1     aabs_p_1_1  -1
    a_1_1     aabs_n_1_1  1
    sigma_1_1  sigma_def_1_1  1
    sigma_1_1  dyn_hull_sigma_1_1  -1
    dx_1_1    dx_def_1_1  1
    dx_1_1    dyn_hull_x_1_1  -1
    dy_1_1    dy_def_1_1  1
    dy_1_1    dyn_hull_y_1_1  -1
    sigma_1_1_0  dyn_hull_up_1_1_0  1
    sigma_1_1_0  dyn_hull_sigma_1_1  1
    sigma_1_1_0  dyn_hull_x_1_1  1
    sigma_1_1_1  dyn_hull_up_1_1_1  1
    sigma_1_1_1  dyn_hull_sigma_1_1  1
    sigma_1_1_1  dyn_hull_x_1_1  0.8660254037844387
    sigma_1_1_1  dyn_hull_y_1_1  0.49999999999999994
    sigma_1_1_2  dyn_hull_up_1_1_2  1
    sigma_1_1_2  dyn_hull_sigma_1_1  1
    sigma_1_1_2  dyn_hull_x_1_1  0.5000000000000001
    sigma_1_1_2  dyn_hull_y_1_1  0.8660254037844386
    sigma_1_1_3  dyn_hull_up_1_1_3  1
    sigma_1_1_3  dyn_hull_sigma_1_1  1
    sigma_1_1_3  dyn_hull_y_1_1  1
    sigma_1_1_4  dyn_hull_up_1_1_4  1
    sigma_1_1_4  dyn_hull_sigma_1_1  1
    sigma_1_1_4  dyn_hull_x_1_1  -0.4999999999999998
    sigma_1_1_4  dyn_hull_y_1_1  0.8660254037844387
    sigma_1_1_5  dyn_hull_up_1_1_5  1
    sigma_1_1_5  dyn_hull_sigma_1_1  1
    sigma_1_1_5  dyn_hull_x_1_1  -0.8660254037844387
    sigma_1_1_5  dyn_hull_y_1_1  0.49999999999999994
    sigma_1_1_6  dyn_hull_up_1_1_6  1
    sigma_1_1_6  dyn_hull_sigma_1_1  1
    sigma_1_1_6  dyn_hull_x_1_1  -1
    sigma_1_1_7  dyn_hull_up_1_1_7  1
    sigma_1_1_7  dyn_hull_sigma_1_1  1
    sigma_1_1_7  dyn_hull_x_1_1  -0.8660254037844388
    sigma_1_1_7  dyn_hull_y_1_1  -0.4999999999999997
    sigma_1_1_8  dyn_hull_up_1_1_8  1
    sigma_1_1_8  dyn_hull_sigma_1_1  1
    sigma_1_1_8  dyn_hull_x_1_1  -0.5000000000000004
    sigma_1_1_8  dyn_hull_y_1_1  -0.8660254037844384
    sigma_1_1_9  dyn_hull_up_1_1_9  1
    sigma_1_1_9  dyn_hull_sigma_1_1  1
    sigma_1_1_9  dyn_hull_y_1_1  -1
    sigma_1_1_10  dyn_hull_up_1_1_10  1
    sigma_1_1_10  dyn_hull_sigma_1_1  1
    sigma_1_1_10  dyn_hull_x_1_1  0.5000000000000001
    sigma_1_1_10  dyn_hull_y_1_1  -0.8660254037844386
    sigma_1_1_11  dyn_hull_up_1_1_11  1
    sigma_1_1_11  dyn_hull_sigma_1_1  1
    sigma_1_1_11  dyn_hull_x_1_1  0.8660254037844384
    sigma_1_1_11  dyn_hull_y_1_1  -0.5000000000000004
    a_1_2     sigma_def_1_2  -8
    a_1_2     speed_update_1_2  -4
    a_1_2     aabs_p_1_2  -1
    a_1_2     aabs_n_1_2  1
    sigma_1_2  sigma_def_1_2  1
    sigma_1_2  dyn_hull_sigma_1_2  -1
    dx_1_2    dx_def_1_2  1
    dx_1_2    dyn_hull_x_1_2  -1
    dy_1_2    dy_def_1_2  1
    dy_1_2    dyn_hull_y_1_2  -1
    sigma_1_2_0  dyn_hull_up_1_2_0  1
    sigma_1_2_0  dyn_hull_sigma_1_2  1
    sigma_1_2_0  dyn_hull_x_1_2  1
    sigma_1_2_1  dyn_hull_up_1_2_1  1
    sigma_1_2_1  dyn_hull_sigma_1_2  1
    sigma_1_2_1  dyn_hull_x_1_2  0.8660254037844387
    sigma_1_2_1  dyn_hull_y_1_2  0.49999999999999994
    sigma_1_2_2  dyn_hull_up_1_2_2  1
    sigma_1_2_2  dyn_hull_sigma_1_2  1
    sigma_1_2_2  dyn_hull_x_1_2  0.5000000000000001
    sigma_1_2_2  dyn_hull_y_1_2  0.8660254037844386
    sigma_1_2_3  dyn_hull_up_1_2_3  1
    sigma_1_2_3  dyn_hull_sigma_1_2  1
    sigma_1_2_3  dyn_hull_y_1_2  1
    sigma_1_2_4  dyn_hull_up_1_2_4  1
    sigma_1_2_4  dyn_hull_sigma_1_2  1
    sigma_1_2_4  dyn_hull_x_1_2  -0.4999999999999998
    sigma_1_2_4  dyn_hull_y_1_2  0.8660254037844387
    sigma_1_2_5  dyn_hull_up_1_2_5  1
    sigma_1_2_5  dyn_hull_sigma_1_2  1
    sigma_1_2_5  dyn_hull_x_1_2  -0.8660254037844387
    sigma_1_2_5  dyn_hull_y_1_2  0.49999999999999994
    sigma_1_2_6  dyn_hull_up_1_2_6  1
    sigma_1_2_6  dyn_hull_sigma_1_2  1
    sigma_1_2_6  dyn_hull_x_1_2  -1
    sigma_1_2_7  dyn_hull_up_1_2_7  1
    sigma_1_2_7  dyn_hull_sigma_1_2  1
    sigma_1_2_7  dyn_hull_x_1_2  -0.8660254037844388
    sigma_1_2_7  dyn_hull_y_1_2  -0.4999999999999997
    sigma_1_2_8  dyn_hull_up_1_2_8  1
    sigma_1_2_8  dyn_hull_sigma_1_2  1
    sigma_1_2_8  dyn_hull_x_1_2  -0.5000000000000004
    sigma_1_2_8  dyn_hull_y_1_2  -0.8660254037844384
    sigma_1_2_9  dyn_hull_up_1_2_9  1
    sigma_1_2_9  dyn_hull_sigma_1_2  1
    sigma_1_2_9  dyn_hull_y_1_2  -1
    sigma_1_2_10  dyn_hull_up_1_2_10  1
    sigma_1_2_10  dyn_hull_sigma_1_2  1
    sigma_1_2_10  dyn_hull_x_1_2  0.5000000000000001
    sigma_1_2_10  dyn_hull_y_1_2  -0.8660254037844386
    sigma_1_2_11  dyn_hull_up_1_2_11  1
    sigma_1_2_11  dyn_hull_sigma_1_2  1
    sigma_1_2_11  dyn_hull_x_1_2  0.8660254037844384
    sigma_1_2_11  dyn_hull_y_1_2  -0.5000000000000004
    a_1_3     sigma_def_1_3  -8
    a_1_3     speed_update_1_3  -4
    a_1_3     aabs_p_1_3  -1
    a_1_3     aabs_n_1_3  1
    sigma_1_3  sigma_def_1_3  1
    sigma_1_3  dyn_hull_sigma_1_3  -1
    dx_1_3    dx_def_1_3  1
    dx_1_3    dyn_hull_x_1_3  -1
    dy_1_3    dy_def_1_3  1
    dy_1_3    dyn_hull_y_1_3  -1
    sigma_1_3_0  dyn_hull_up_1_3_0  1
    sigma_1_3_0  dyn_hull_sigma_1_3  1
    sigma_1_3_0  dyn_hull_x_1_3  1
    sigma_1_3_1  dyn_hull_up_1_3_1  1
    sigma_1_3_1  dyn_hull_sigma_1_3  1
    sigma_1_3_1  dyn_hull_x_1_3  0.8660254037844387
    sigma_1_3_1  dyn_hull_y_1_3  0.49999999999999994
    sigma_1_3_2  dyn_hull_up_1_3_2  1
    sigma_1_3_2  dyn_hull_sigma_1_3  1
    sigma_1_3_2  dyn_hull_x_1_3  0.5000000000000001
    sigma_1_3_2  dyn_hull_y_1_3  0.8660254037844386
    sigma_1_3_3  dyn_hull_up_1_3_3  1
    sigma_1_3_3  dyn_hull_sigma_1_3  1
    sigma_1_3_3  dyn_hull_y_1_3  1
    sigma_1_3_4  dyn_hull_up_1_3_4  1
    sigma_1_3_4  dyn_hull_sigma_1_3  1
    sigma_1_3_4  dyn_hull_x_1_3  -0.4999999999999998
    sigma_1_3_4  dyn_hull_y_1_3  0.8660254037844387
    sigma_1_3_5  dyn_hull_up_1_3_5  1
    sigma_1_3_5  dyn_hull_sigma_1_3  1
    sigma_1_3_5  dyn_hull_x_1_3  -0.8660254037844387
    sigma_1_3_5  dyn_hull_y_1_3  0.49999999999999994
    sigma_1_3_6  dyn_hull_up_1_3_6  1
    sigma_1_3_6  dyn_hull_sigma_1_3  1
    sigma_1_3_6  dyn_hull_x_1_3  -1
    sigma_1_3_7  dyn_hull_up_1_3_7  1
    sigma_1_3_7  dyn_hull_sigma_1_3  1
    sigma_1_3_7  dyn_hull_x_1_3  -0.8660254037844388
    sigma_1_3_7  dyn_hull_y_1_3  -0.4999999999999997
    sigma_1_3_8  dyn_hull_up_1_3_8  1
    sigma_1_3_8  dyn_hull_sigma_1_3  1
    sigma_1_3_8  dyn_hull_x_1_3  -0.5000000000000004
    sigma_1_3_8  dyn_hull_y_1_3  -0.8660254037844384
    sigma_1_3_9  dyn_hull_up_1_3_9  1
    sigma_1_3_9  dyn_hull_sigma_1_3  1
    sigma_1_3_9  dyn_hull_y_1_3  -1
    sigma_1_3_10  dyn_hull_up_1_3_10  1
    sigma_1_3_10  dyn_hull_sigma_1_3  1
    sigma_1_3_10  dyn_hull_x_1_3  0.5000000000000001
    sigma_1_3_10  dyn_hull_y_1_3  -0.8660254037844386
    sigma_1_3_11  dyn_hull_up_1_3_11  1
    sigma_1_3_11  dyn_hull_sigma_1_3  1
    sigma_1_3_11  dyn_hull_x_1_3  0.8660254037844384
    sigma_1_3_11  dyn_hull_y_1_3  -0.5000000000000004
    a_1_4     sigma_def_1_4  -8
    a_1_4     speed_update_1_4  -4
    a_1_4     aabs_p_1_4  -1
    a_1_4     aabs_n_1_4  1
    sigma_1_4  sigma_def_1_4  1
    sigma_1_4  dyn_hull_sigma_1_4  -1
    dx_1_4    dx_def_1_4  1
    dx_1_4    dyn_hull_x_1_4  -1
    dy_1_4    dy_def_1_4  1
    dy_1_4    dyn_hull_y_1_4  -1
    sigma_1_4_0  dyn_hull_up_1_4_0  1
    sigma_1_4_0  dyn_hull_sigma_1_4  1
    sigma_1_4_0  dyn_hull_x_1_4  1
    sigma_1_4_1  dyn_hull_up_1_4_1  1
    sigma_1_4_1  dyn_hull_sigma_1_4  1
    sigma_1_4_1  dyn_hull_x_1_4  0.8660254037844387
    sigma_1_4_1  dyn_hull_y_1_4  0.49999999999999994
    sigma_1_4_2  dyn_hull_up_1_4_2  1
    sigma_1_4_2  dyn_hull_sigma_1_4  1
    sigma_1_4_2  dyn_hull_x_1_4  0.5000000000000001
    sigma_1_4_2  dyn_hull_y_1_4  0.8660254037844386
    sigma_1_4_3  dyn_hull_up_1_4_3  1
    sigma_1_4_3  dyn_hull_sigma_1_4  1
    sigma_1_4_3  dyn_hull_y_1_4  1
    sigma_1_4_4  dyn_hull_up_1_4_4  1
    sigma_1_4_4  dyn_hull_sigma_1_4  1
    sigma_1_4_4  dyn_hull_x_1_4  -0.4999999999999998
    sigma_1_4_4  dyn_hull_y_1_4  0.8660254037844387
    sigma_1_4_5  dyn_hull_up_1_4_5  1
    sigma_1_4_5  dyn_hull_sigma_1_4  1
    sigma_1_4_5  dyn_hull_x_1_4  -0.8660254037844387
    sigma_1_4_5  dyn_hull_y_1_4  0.49999999999999994
    sigma_1_4_6  dyn_hull_up_1_4_6  1
    sigma_1_4_6  dyn_hull_sigma_1_4  1
    sigma_1_4_6  dyn_hull_x_1_4  -1
    sigma_1_4_7  dyn_hull_up_1_4_7  1
    sigma_1_4_7  dyn_hull_sigma_1_4  1
    sigma_1_4_7  dyn_hull_x_1_4  -0.8660254037844388
    sigma_1_4_7  dyn_hull_y_1_4  -0.4999999999999997
    sigma_1_4_8  dyn_hull_up_1_4_8  1
    sigma_1_4_8  dyn_hull_sigma_1_4  1
    sigma_1_4_8  dyn_hull_x_1_4  -0.5000000000000004
    sigma_1_4_8  dyn_hull_y_1_4  -0.8660254037844384
    sigma_1_4_9  dyn_hull_up_1_4_9  1
    sigma_1_4_9  dyn_hull_sigma_1_4  1
    sigma_1_4_9  dyn_hull_y_1_4  -1
    sigma_1_4_10  dyn_hull_up_1_4_10  1
    sigma_1_4_10  dyn_hull_sigma_1_4  1
    sigma_1_4_10  dyn_hull_x_1_4  0.5000000000000001
    sigma_1_4_10  dyn_hull_y_1_4  -0.8660254037844386
    sigma_1_4_11  dyn_hull_up_1_4_11  1
    sigma_1_4_11  dyn_hull_sigma_1_4  1
    sigma_1_4_11  dyn_hull_x_1_4  0.8660254037844384
    sigma_1_4_11  dyn_hull_y_1_4  -0.5000000000000004
    a_1_5     sigma_def_1_5  -8
    a_1_5     speed_update_1_5  -4
    a_1_5     aabs_p_1_5  -1
    a_1_5     aabs_n_1_5  1
    sigma_1_5  sigma_def_1_5  1
    sigma_1_5  dyn_hull_sigma_1_5  -1
    dx_1_5    dx_def_1_5  1
    dx_1_5    dyn_hull_x_1_5  -1
    dy_1_5    dy_def_1_5  1
    dy_1_5    dyn_hull_y_1_5  -1
    sigma_1_5_0  dyn_hull_up_1_5_0  1
    sigma_1_5_0  dyn_hull_sigma_1_5  1
    sigma_1_5_0  dyn_hull_x_1_5  1
    sigma_1_5_1  dyn_hull_up_1_5_1  1
    sigma_1_5_1  dyn_hull_sigma_1_5  1
    sigma_1_5_1  dyn_hull_x_1_5  0.8660254037844387
    sigma_1_5_1  dyn_hull_y_1_5  0.49999999999999994
    sigma_1_5_2  dyn_hull_up_1_5_2  1
    sigma_1_5_2  dyn_hull_sigma_1_5  1
    sigma_1_5_2  dyn_hull_x_1_5  0.5000000000000001
    sigma_1_5_2  dyn_hull_y_1_5  0.8660254037844386
    sigma_1_5_3  dyn_hull_up_1_5_3  1
    sigma_1_5_3  dyn_hull_sigma_1_5  1
    sigma_1_5_3  dyn_hull_y_1_5  1
    sigma_1_5_4  dyn_hull_up_1_5_4  1
    sigma_1_5_4  dyn_hull_sigma_1_5  1
    sigma_1_5_4  dyn_hull_x_1_5  -0.4999999999999998
    sigma_1_5_4  dyn_hull_y_1_5  0.8660254037844387
    sigma_1_5_5  dyn_hull_up_1_5_5  1
    sigma_1_5_5  dyn_hull_sigma_1_5  1
    sigma_1_5_5  dyn_hull_x_1_5  -0.8660254037844387
    sigma_1_5_5  dyn_hull_y_1_5  0.49999999999999994
    sigma_1_5_6  dyn_hull_up_1_5_6  1
    sigma_1_5_6  dyn_hull_sigma_1_5  1
    sigma_1_5_6  dyn_hull_x_1_5  -1
    sigma_1_5_7  dyn_hull_up_1_5_7  1
    sigma_1_5_7  dyn_hull_sigma_1_5  1
    sigma_1_5_7  dyn_hull_x_1_5  -0.8660254037844388
    sigma_1_5_7  dyn_hull_y_1_5  -0.4999999999999997
    sigma_1_5_8  dyn_hull_up_1_5_8  1
    sigma_1_5_8  dyn_hull_sigma_1_5  1
    sigma_1_5_8  dyn_hull_x_1_5  -0.5000000000000004
    sigma_1_5_8  dyn_hull_y_1_5  -0.8660254037844384
    sigma_1_5_9  dyn_hull_up_1_5_9  1
    sigma_1_5_9  dyn_hull_sigma_1_5  1
    sigma_1_5_9  dyn_hull_y_1_5  -1
    sigma_1_5_10  dyn_hull_up_1_5_10  1
    sigma_1_5_10  dyn_hull_sigma_1_5  1
    sigma_1_5_10  dyn_hull_x_1_5  0.5000000000000001
    sigma_1_5_10  dyn_hull_y_1_5  -0.8660254037844386
    sigma_1_5_11  dyn_hull_up_1_5_11  1
    sigma_1_5_11  dyn_hull_sigma_1_5  1
    sigma_1_5_11  dyn_hull_x_1_5  0.8660254037844384
    sigma_1_5_11  dyn_hull_y_1_5  -0.5000000000000004
    a_1_6     sigma_def_1_6  -8
    a_1_6     speed_update_1_6  -4
    a_1_6     aabs_p_1_6  -1
    a_1_6     aabs_n_1_6  1
    sigma_1_6  sigma_def_1_6  1
    sigma_1_6  dyn_hull_sigma_1_6  -1
    dx_1_6    dx_def_1_6  1
    dx_1_6    dyn_hull_x_1_6  -1
    dy_1_6    dy_def_1_6  1
    dy_1_6    dyn_hull_y_1_6  -1
    sigma_1_6_0  dyn_hull_up_1_6_0  1
    sigma_1_6_0  dyn_hull_sigma_1_6  1
    sigma_1_6_0  dyn_hull_x_1_6  1
    sigma_1_6_1  dyn_hull_up_1_6_1  1
    sigma_1_6_1  dyn_hull_sigma_1_6  1
    sigma_1_6_1  dyn_hull_x_1_6  0.8660254037844387
    sigma_1_6_1  dyn_hull_y_1_6  0.49999999999999994
    sigma_1_6_2  dyn_hull_up_1_6_2  1
    sigma_1_6_2  dyn_hull_sigma_1_6  1
    sigma_1_6_2  dyn_hull_x_1_6  0.5000000000000001
    sigma_1_6_2  dyn_hull_y_1_6  0.8660254037844386
    sigma_1_6_3  dyn_hull_up_1_6_3  1
    sigma_1_6_3  dyn_hull_sigma_1_6  1
    sigma_1_6_3  dyn_hull_y_1_6  1
    sigma_1_6_4  dyn_hull_up_1_6_4  1
    sigma_1_6_4  dyn_hull_sigma_1_6  1
    sigma_1_6_4  dyn_hull_x_1_6  -0.4999999999999998
    sigma_1_6_4  dyn_hull_y_1_6  0.8660254037844387
    sigma_1_6_5  dyn_hull_up_1_6_5  1
    sigma_1_6_5  dyn_hull_sigma_1_6  1
    sigma_1_6_5  dyn_hull_x_1_6  -0.8660254037844387
    sigma_1_6_5  dyn_hull_y_1_6  0.49999999999999994
    sigma_1_6_6  dyn_hull_up_1_6_6  1
    sigma_1_6_6  dyn_hull_sigma_1_6  1
    sigma_1_6_6  dyn_hull_x_1_6  -1
    sigma_1_6_7  dyn_hull_up_1_6_7  1
    sigma_1_6_7  dyn_hull_sigma_1_6  1
    sigma_1_6_7  dyn_hull_x_1_6  -0.8660254037844388
    sigma_1_6_7  dyn_hull_y_1_6  -0.4999999999999997
    sigma_1_6_8  dyn_hull_up_1_6_8  1
    sigma_1_6_8  dyn_hull_sigma_1_6  1
    sigma_1_6_8  dyn_hull_x_1_6  -0.5000000000000004
    sigma_1_6_8  dyn_hull_y_1_6  -0.8660254037844384
    sigma_1_6_9  dyn_hull_up_1_6_9  1
    sigma_1_6_9  dyn_hull_sigma_1_6  1
    sigma_1_6_9  dyn_hull_y_1_6  -1
    sigma_1_6_10  dyn_hull_up_1_6_10  1
    sigma_1_6_10  dyn_hull_sigma_1_6  1
    sigma_1_6_10  dyn_hull_x_1_6  0.5000000000000001
    sigma_1_6_10  dyn_hull_y_1_6  -0.8660254037844386
    sigma_1_6_11  dyn_hull_up_1_6_11  1
    sigma_1_6_11  dyn_hull_sigma_1_6  1
    sigma_1_6_11  dyn_hull_x_1_6  0.8660254037844384
    sigma_1_6_11  dyn_hull_y_1_6  -0.5000000000000004
    a_1_7     sigma_def_1_7  -8
    a_1_7     speed_update_1_7  -4
    a_1_7     aabs_p_1_7  -1
    a_1_7     aabs_n_1_7  1
    sigma_1_7  sigma_def_1_7  1
    sigma_1_7  dyn_hull_sigma_1_7  -1
    dx_1_7    dx_def_1_7  1
    dx_1_7    dyn_hull_x_1_7  -1
    dy_1_7    dy_def_1_7  1
    dy_1_7    dyn_hull_y_1_7  -1
    sigma_1_7_0  dyn_hull_up_1_7_0  1
    sigma_1_7_0  dyn_hull_sigma_1_7  1
    sigma_1_7_0  dyn_hull_x_1_7  1
    sigma_1_7_1  dyn_hull_up_1_7_1  1
    sigma_1_7_1  dyn_hull_sigma_1_7  1
    sigma_1_7_1  dyn_hull_x_1_7  0.8660254037844387
    sigma_1_7_1  dyn_hull_y_1_7  0.49999999999999994
    sigma_1_7_2  dyn_hull_up_1_7_2  1
    sigma_1_7_2  dyn_hull_sigma_1_7  1
    sigma_1_7_2  dyn_hull_x_1_7  0.5000000000000001
    sigma_1_7_2  dyn_hull_y_1_7  0.8660254037844386
    sigma_1_7_3  dyn_hull_up_1_7_3  1
    sigma_1_7_3  dyn_hull_sigma_1_7  1
    sigma_1_7_3  dyn_hull_y_1_7  1
    sigma_1_7_4  dyn_hull_up_1_7_4  1
    sigma_1_7_4  dyn_hull_sigma_1_7  1
    sigma_1_7_4  dyn_hull_x_1_7  -0.4999999999999998
    sigma_1_7_4  dyn_hull_y_1_7  0.8660254037844387
    sigma_1_7_5  dyn_hull_up_1_7_5  1
    sigma_1_7_5  dyn_hull_sigma_1_7  1
    sigma_1_7_5  dyn_hull_x_1_7  -0.8660254037844387
    sigma_1_7_5  dyn_hull_y_1_7  0.49999999999999994
    sigma_1_7_6  dyn_hull_up_1_7_6  1
    sigma_1_7_6  dyn_hull_sigma_1_7  1
    sigma_1_7_6  dyn_hull_x_1_7  -1
    sigma_1_7_7  dyn_hull_up_1_7_7  1
    sigma_1_7_7  dyn_hull_sigma_1_7  1
    sigma_1_7_7  dyn_hull_x_1_7  -0.8660254037844388
    sigma_1_7_7  dyn_hull_y_1_7  -0.4999999999999997
    sigma_1_7_8  dyn_hull_up_1_7_8  1
    sigma_1_7_8  dyn_hull_sigma_1_7  1
    sigma_1_7_8  dyn_hull_x_1_7  -0.5000000000000004
    sigma_1_7_8  dyn_hull_y_1_7  -0.8660254037844384
    sigma_1_7_9  dyn_hull_up_1_7_9  1
    sigma_1_7_9  dyn_hull_sigma_1_7  1
    sigma_1_7_9  dyn_hull_y_1_7  -1
    sigma_1_7_10  dyn_hull_up_1_7_10  1
    sigma_1_7_10  dyn_hull_sigma_1_7  1
    sigma_1_7_10  dyn_hull_x_1_7  0.5000000000000001
    sigma_1_7_10  dyn_hull_y_1_7  -0.8660254037844386
    sigma_1_7_11  dyn_hull_up_1_7_11  1
    sigma_1_7_11  dyn_hull_sigma_1_7  1
    sigma_1_7_11  dyn_hull_x_1_7  0.8660254037844384
    sigma_1_7_11  dyn_hull_y_1_7  -0.5000000000000004
    a_1_8     sigma_def_1_8  -8
    a_1_8     speed_update_1_8  -4
    a_1_8     aabs_p_1_8  -1
    a_1_8     aabs_n_1_8  1
    sigma_1_8  sigma_def_1_8  1
    sigma_1_8  dyn_hull_sigma_1_8  -1
    dx_1_8    dx_def_1_8  1
    dx_1_8    dyn_hull_x_1_8  -1
    dy_1_8    dy_def_1_8  1
    dy_1_8    dyn_hull_y_1_8  -1
    sigma_1_8_0  dyn_hull_up_1_8_0  1
    sigma_1_8_0  dyn_hull_sigma_1_8  1
    sigma_1_8_0  dyn_hull_x_1_8  1
    sigma_1_8_1  dyn_hull_up_1_8_1  1
    sigma_1_8_1  dyn_hull_sigma_1_8  1
    sigma_1_8_1  dyn_hull_x_1_8  0.8660254037844387
    sigma_1_8_1  dyn_hull_y_1_8  0.49999999999999994
    sigma_1_8_2  dyn_hull_up_1_8_2  1
    sigma_1_8_2  dyn_hull_sigma_1_8  1
    sigma_1_8_2  dyn_hull_x_1_8  0.5000000000000001
    sigma_1_8_2  dyn_hull_y_1_8  0.8660254037844386
    sigma_1_8_3  dyn_hull_up_1_8_3  1
    sigma_1_8_3  dyn_hull_sigma_1_8  1
    sigma_1_8_3  dyn_hull_y_1_8  1
    sigma_1_8_4  dyn_hull_up_1_8_4  1
    sigma_1_8_4  dyn_hull_sigma_1_8  1
    sigma_1_8_4  dyn_hull_x_1_8  -0.4999999999999998
    sigma_1_8_4  dyn_hull_y_1_8  0.8660254037844387
    sigma_1_8_5  dyn_hull_up_1_8_5  1
    sigma_1_8_5  dyn_hull_sigma_1_8  1
    sigma_1_8_5  dyn_hull_x_1_8  -0.8660254037844387
    sigma_1_8_5  dyn_hull_y_1_8  0.49999999999999994
    sigma_1_8_6  dyn_hull_up_1_8_6  1
    sigma_1_8_6  dyn_hull_sigma_1_8  1
    sigma_1_8_6  dyn_hull_x_1_8  -1
    sigma_1_8_7  dyn_hull_up_1_8_7  1
    sigma_1_8_7  dyn_hull_sigma_1_8  1
    sigma_1_8_7  dyn_hull_x_1_8  -0.8660254037844388
    sigma_1_8_7  dyn_hull_y_1_8  -0.4999999999999997
    sigma_1_8_8  dyn_hull_up_1_8_8  1
    sigma_1_8_8  dyn_hull_sigma_1_8  1
    sigma_1_8_8  dyn_hull_x_1_8  -0.5000000000000004
    sigma_1_8_8  dyn_hull_y_1_8  -0.8660254037844384
    sigma_1_8_9  dyn_hull_up_1_8_9  1
    sigma_1_8_9  dyn_hull_sigma_1_8  1
    sigma_1_8_9  dyn_hull_y_1_8  -1
    sigma_1_8_10  dyn_hull_up_1_8_10  1
    sigma_1_8_10  dyn_hull_sigma_1_8  1
    sigma_1_8_10  dyn_hull_x_1_8  0.5000000000000001
    sigma_1_8_10  dyn_hull_y_1_8  -0.8660254037844386
    sigma_1_8_11  dyn_hull_up_1_8_11  1
    sigma_1_8_11  dyn_hull_sigma_1_8  1
    sigma_1_8_11  dyn_hull_x_1_8  0.8660254037844384
    sigma_1_8_11  dyn_hull_y_1_8  -0.5000000000000004
    a_1_9     sigma_def_1_9  -8
    a_1_9     speed_update_1_9  -4
    a_1_9     aabs_p_1_9  -1
    a_1_9     aabs_n_1_9  1
    sigma_1_9  sigma_def_1_9  1
    sigma_1_9  dyn_hull_sigma_1_9  -1
    dx_1_9    dx_def_1_9  1
    dx_1_9    dyn_hull_x_1_9  -1
    dy_1_9    dy_def_1_9  1
    dy_1_9    dyn_hull_y_1_9  -1
    sigma_1_9_0  dyn_hull_up_1_9_0  1
    sigma_1_9_0  dyn_hull_sigma_1_9  1
    sigma_1_9_0  dyn_hull_x_1_9  1
    sigma_1_9_1  dyn_hull_up_1_9_1  1
    sigma_1_9_1  dyn_hull_sigma_1_9  1
    sigma_1_9_1  dyn_hull_x_1_9  0.8660254037844387
    sigma_1_9_1  dyn_hull_y_1_9  0.49999999999999994
    sigma_1_9_2  dyn_hull_up_1_9_2  1
    sigma_1_9_2  dyn_hull_sigma_1_9  1
    sigma_1_9_2  dyn_hull_x_1_9  0.5000000000000001
    sigma_1_9_2  dyn_hull_y_1_9  0.8660254037844386
    sigma_1_9_3  dyn_hull_up_1_9_3  1
    sigma_1_9_3  dyn_hull_sigma_1_9  1
    sigma_1_9_3  dyn_hull_y_1_9  1
    sigma_1_9_4  dyn_hull_up_1_9_4  1
    sigma_1_9_4  dyn_hull_sigma_1_9  1
    sigma_1_9_4  dyn_hull_x_1_9  -0.4999999999999998
    sigma_1_9_4  dyn_hull_y_1_9  0.8660254037844387
    sigma_1_9_5  dyn_hull_up_1_9_5  1
    sigma_1_9_5  dyn_hull_sigma_1_9  1
    sigma_1_9_5  dyn_hull_x_1_9  -0.8660254037844387
    sigma_1_9_5  dyn_hull_y_1_9  0.49999999999999994
    sigma_1_9_6  dyn_hull_up_1_9_6  1
    sigma_1_9_6  dyn_hull_sigma_1_9  1
    sigma_1_9_6  dyn_hull_x_1_9  -1
    sigma_1_9_7  dyn_hull_up_1_9_7  1
    sigma_1_9_7  dyn_hull_sigma_1_9  1
    sigma_1_9_7  dyn_hull_x_1_9  -0.8660254037844388
    sigma_1_9_7  dyn_hull_y_1_9  -0.4999999999999997
    sigma_1_9_8  dyn_hull_up_1_9_8  1
    sigma_1_9_8  dyn_hull_sigma_1_9  1
    sigma_1_9_8  dyn_hull_x_1_9  -0.5000000000000004
    sigma_1_9_8  dyn_hull_y_1_9  -0.8660254037844384
    sigma_1_9_9  dyn_hull_up_1_9_9  1
    sigma_1_9_9  dyn_hull_sigma_1_9  1
    sigma_1_9_9  dyn_hull_y_1_9  -1
    sigma_1_9_10  dyn_hull_up_1_9_10  1
    sigma_1_9_10  dyn_hull_sigma_1_9  1
    sigma_1_9_10  dyn_hull_x_1_9  0.5000000000000001
    sigma_1_9_10  dyn_hull_y_1_9  -0.8660254037844386
    sigma_1_9_11  dyn_hull_up_1_9_11  1
    sigma_1_9_11  dyn_hull_sigma_1_9  1
    sigma_1_9_11  dyn_hull_x_1_9  0.8660254037844384
    sigma_1_9_11  dyn_hull_y_1_9  -0.5000000000000004
    a_1_10    sigma_def_1_10  -8
    a_1_10    speed_update_1_10  -4
    a_1_10    aabs_p_1_10  -1
    a_1_10    aabs_n_1_10  1
    sigma_1_10  sigma_def_1_10  1
    sigma_1_10  dyn_hull_sigma_1_10  -1
    dx_1_10   dx_def_1_10  1
    dx_1_10   dyn_hull_x_1_10  -1
    dy_1_10   dy_def_1_10  1
    dy_1_10   dyn_hull_y_1_10  -1
    sigma_1_10_0  dyn_hull_up_1_10_0  1
    sigma_1_10_0  dyn_hull_sigma_1_10  1
    sigma_1_10_0  dyn_hull_x_1_10  1
    sigma_1_10_1  dyn_hull_up_1_10_1  1
    sigma_1_10_1  dyn_hull_sigma_1_10  1
    sigma_1_10_1  dyn_hull_x_1_10  0.8660254037844387
    sigma_1_10_1  dyn_hull_y_1_10  0.49999999999999994
    sigma_1_10_2  dyn_hull_up_1_10_2  1
    sigma_1_10_2  dyn_hull_sigma_1_10  1
    sigma_1_10_2  dyn_hull_x_1_10  0.5000000000000001
    sigma_1_10_2  dyn_hull_y_1_10  0.8660254037844386
    sigma_1_10_3  dyn_hull_up_1_10_3  1
    sigma_1_10_3  dyn_hull_sigma_1_10  1
    sigma_1_10_3  dyn_hull_y_1_10  1
    sigma_1_10_4  dyn_hull_up_1_10_4  1
    sigma_1_10_4  dyn_hull_sigma_1_10  1
    sigma_1_10_4  dyn_hull_x_1_10  -0.4999999999999998
    sigma_1_10_4  dyn_hull_y_1_10  0.8660254037844387
    sigma_1_10_5  dyn_hull_up_1_10_5  1
    sigma_1_10_5  dyn_hull_sigma_1_10  1
    sigma_1_10_5  dyn_hull_x_1_10  -0.8660254037844387
    sigma_1_10_5  dyn_hull_y_1_10  0.49999999999999994
    sigma_1_10_6  dyn_hull_up_1_10_6  1
    sigma_1_10_6  dyn_hull_sigma_1_10  1
    sigma_1_10_6  dyn_hull_x_1_10  -1
    sigma_1_10_7  dyn_hull_up_1_10_7  1
    sigma_1_10_7  dyn_hull_sigma_1_10  1
    sigma_1_10_7  dyn_hull_x_1_10  -0.8660254037844388
    sigma_1_10_7  dyn_hull_y_1_10  -0.4999999999999997
    sigma_1_10_8  dyn_hull_up_1_10_8  1
    sigma_1_10_8  dyn_hull_sigma_1_10  1
    sigma_1_10_8  dyn_hull_x_1_10  -0.5000000000000004
    sigma_1_10_8  dyn_hull_y_1_10  -0.8660254037844384
    sigma_1_10_9  dyn_hull_up_1_10_9  1
    sigma_1_10_9  dyn_hull_sigma_1_10  1
    sigma_1_10_9  dyn_hull_y_1_10  -1
    sigma_1_10_10  dyn_hull_up_1_10_10  1
    sigma_1_10_10  dyn_hull_sigma_1_10  1
    sigma_1_10_10  dyn_hull_x_1_10  0.5000000000000001
    sigma_1_10_10  dyn_hull_y_1_10  -0.8660254037844386
    sigma_1_10_11  dyn_hull_up_1_10_11  1
    sigma_1_10_11  dyn_hull_sigma_1_10  1
    sigma_1_10_11  dyn_hull_x_1_10  0.8660254037844384
    sigma_1_10_11  dyn_hull_y_1_10  -0.5000000000000004
    a_1_11    sigma_def_1_11  -8
    a_1_11    speed_update_1_11  -4
    a_1_11    aabs_p_1_11  -1
    a_1_11    aabs_n_1_11  1
    sigma_1_11  sigma_def_1_11  1
    sigma_1_11  dyn_hull_sigma_1_11  -1
    dx_1_11   dx_def_1_11  1
    dx_1_11   dyn_hull_x_1_11  -1
    dy_1_11   dy_def_1_11  1
    dy_1_11   dyn_hull_y_1_11  -1
    sigma_1_11_0  dyn_hull_up_1_11_0  1
    sigma_1_11_0  dyn_hull_sigma_1_11  1
    sigma_1_11_0  dyn_hull_x_1_11  1
    sigma_1_11_1  dyn_hull_up_1_11_1  1
    sigma_1_11_1  dyn_hull_sigma_1_11  1
    sigma_1_11_1  dyn_hull_x_1_11  0.8660254037844387
    sigma_1_11_1  dyn_hull_y_1_11  0.49999999999999994
    sigma_1_11_2  dyn_hull_up_1_11_2  1
    sigma_1_11_2  dyn_hull_sigma_1_11  1
    sigma_1_11_2  dyn_hull_x_1_11  0.5000000000000001
    sigma_1_11_2  dyn_hull_y_1_11  0.8660254037844386
    sigma_1_11_3  dyn_hull_up_1_11_3  1
    sigma_1_11_3  dyn_hull_sigma_1_11  1
    sigma_1_11_3  dyn_hull_y_1_11  1
    sigma_1_11_4  dyn_hull_up_1_11_4  1
    sigma_1_11_4  dyn_hull_sigma_1_11  1
    sigma_1_11_4  dyn_hull_x_1_11  -0.4999999999999998
    sigma_1_11_4  dyn_hull_y_1_11  0.8660254037844387
    sigma_1_11_5  dyn_hull_up_1_11_5  1
    sigma_1_11_5  dyn_hull_sigma_1_11  1
    sigma_1_11_5  dyn_hull_x_1_11  -0.8660254037844387
    sigma_1_11_5  dyn_hull_y_1_11  0.49999999999999994
    sigma_1_11_6  dyn_hull_up_1_11_6  1
    sigma_1_11_6  dyn_hull_sigma_1_11  1
    sigma_1_11_6  dyn_hull_x_1_11  -1
    sigma_1_11_7  dyn_hull_up_1_11_7  1
    sigma_1_11_7  dyn_hull_sigma_1_11  1
    sigma_1_11_7  dyn_hull_x_1_11  -0.8660254037844388
    sigma_1_11_7  dyn_hull_y_1_11  -0.4999999999999997
    sigma_1_11_8  dyn_hull_up_1_11_8  1
    sigma_1_11_8  dyn_hull_sigma_1_11  1
    sigma_1_11_8  dyn_hull_x_1_11  -0.5000000000000004
    sigma_1_11_8  dyn_hull_y_1_11  -0.8660254037844384
    sigma_1_11_9  dyn_hull_up_1_11_9  1
    sigma_1_11_9  dyn_hull_sigma_1_11  1
    sigma_1_11_9  dyn_hull_y_1_11  -1
    sigma_1_11_10  dyn_hull_up_1_11_10  1
    sigma_1_11_10  dyn_hull_sigma_1_11  1
    sigma_1_11_10  dyn_hull_x_1_11  0.5000000000000001
    sigma_1_11_10  dyn_hull_y_1_11  -0.8660254037844386
    sigma_1_11_11  dyn_hull_up_1_11_11  1
    sigma_1_11_11  dyn_hull_sigma_1_11  1
    sigma_1_11_11  dyn_hull_x_1_11  0.8660254037844384
    sigma_1_11_11  dyn_hull_y_1_11  -0.5000000000000004
    lead_x_0_0  obj       0
    lead_y_0_0  obj       0
    lead_x_0_1  sweep_0_1_1_xp_1  -1
    lead_x_0_1  sweep_0_1_1_xn_1  1
    lead_y_0_1  sweep_0_1_1_yp_1  -1
    lead_y_0_1  sweep_0_1_1_yn_1  1
    lead_x_0_2  sweep_0_1_2_xp_1  -1
    lead_x_0_2  sweep_0_1_2_xn_1  1
    lead_y_0_2  sweep_0_1_2_yp_1  -1
    lead_y_0_2  sweep_0_1_2_yn_1  1
    lead_x_0_3  sweep_0_1_3_xp_1  -1
    lead_x_0_3  sweep_0_1_3_xn_1  1
    lead_y_0_3  sweep_0_1_3_yp_1  -1
    lead_y_0_3  sweep_0_1_3_yn_1  1
    lead_x_0_4  sweep_0_1_4_xp_1  -1
    lead_x_0_4  sweep_0_1_4_xn_1  1
    lead_y_0_4  sweep_0_1_4_yp_1  -1
    lead_y_0_4  sweep_0_1_4_yn_1  1
    lead_x_0_5  sweep_0_1_5_xp_1  -1
    lead_x_0_5  sweep_0_1_5_xn_1  1
    lead_y_0_5  sweep_0_1_5_yp_1  -1
    lead_y_0_5  sweep_0_1_5_yn_1  1
    lead_x_0_6  sweep_0_1_6_xp_1  -1
    lead_x_0_6  sweep_0_1_6_xn_1  1
    lead_y_0_6  sweep_0_1_6_yp_1  -1
    lead_y_0_6  sweep_0_1_6_yn_1  1
    lead_x_0_7  sweep_0_1_7_xp_1  -1
    lead_x_0_7  sweep_0_1_7_xn_1  1
    lead_y_0_7  sweep_0_1_7_yp_1  -1
    lead_y_0_7  sweep_0_1_7_yn_1  1
    lead_x_0_8  sweep_0_1_8_xp_1  -1
    lead_x_0_8  sweep_0_1_8_xn_1  1
    lead_y_0_8  sweep_0_1_8_yp_1  -1
    lead_y_0_8  sweep_0_1_8_yn_1  1
    lead_x_0_9  sweep_0_1_9_xp_1  -1
    lead_x_0_9  sweep_0_1_9_xn_1  1
    lead_y_0_9  sweep_0_1_9_yp_1  -1
    lead_y_0_9  sweep_0_1_9_yn_1  1
    lead_x_0_10  sweep_0_1_10_xp_1  -1
    lead_x_0_10  sweep_0_1_10_xn_1  1
    lead_y_0_10  sweep_0_1_10_yp_1  -1
    lead_y_0_10  sweep_0_1_10_yn_1  1
    lead_x_0_11  sweep_0_1_11_xp_1  -1
    lead_x_0_11  sweep_0_1_11_xn_1  1
    lead_y_0_11  sweep_0_1_11_yp_1  -1
    lead_y_0_11  sweep_0_1_11_yn_1  1
    lead_x_1_0  obj       0
    lead_y_1_0  obj       0
    lead_x_1_1  lead_x_up_1_1_0  1
    lead_x_1_1  lead_x_lo_1_1_0  -1
    lead_x_1_1  lead_x_up_1_1_1  1
    lead_x_1_1  lead_x_lo_1_1_1  -1
    lead_x_1_1  lead_x_up_1_1_2  1
    lead_x_1_1  lead_x_lo_1_1_2  -1
    lead_x_1_1  lead_x_up_1_1_3  1
    lead_x_1_1  lead_x_lo_1_1_3  -1
    lead_x_1_1  lead_x_up_1_1_4  1
    lead_x_1_1  lead_x_lo_1_1_4  -1
    lead_x_1_1  lead_x_up_1_1_5  1
    lead_x_1_1  lead_x_lo_1_1_5  -1
    lead_x_1_1  lead_x_up_1_1_6  1
    lead_x_1_1  lead_x_lo_1_1_6  -1
    lead_x_1_1  lead_x_up_1_1_7  1
    lead_x_1_1  lead_x_lo_1_1_7  -1
    lead_x_1_1  lead_x_up_1_1_8  1
    lead_x_1_1  lead_x_lo_1_1_8  -1
    lead_x_1_1  lead_x_up_1_1_9  1
    lead_x_1_1  lead_x_lo_1_1_9  -1
    lead_x_1_1  lead_x_up_1_1_10  1
    lead_x_1_1  lead_x_lo_1_1_10  -1
    lead_x_1_1  lead_x_up_1_1_11  1
    lead_x_1_1  lead_x_lo_1_1_11  -1
    lead_x_1_1  sweep_0_1_1_xp_1  1
    lead_x_1_1  sweep_0_1_1_xn_1  -1
    lead_y_1_1  lead_y_up_1_1_0  1
    lead_y_1_1  lead_y_lo_1_1_0  -1
    lead_y_1_1  lead_y_up_1_1_1  1
    lead_y_1_1  lead_y_lo_1_1_1  -1
    lead_y_1_1  lead_y_up_1_1_2  1
    lead_y_1_1  lead_y_lo_1_1_2  -1
    lead_y_1_1  lead_y_up_1_1_3  1
    lead_y_1_1  lead_y_lo_1_1_3  -1
    lead_y_1_1  lead_y_up_1_1_4  1
    lead_y_1_1  lead_y_lo_1_1_4  -1
    lead_y_1_1  lead_y_up_1_1_5  1
    lead_y_1_1  lead_y_lo_1_1_5  -1
    lead_y_1_1  lead_y_up_1_1_6  1
    lead_y_1_1  lead_y_lo_1_1_6  -1
    lead_y_1_1  lead_y_up_1_1_7  1
    lead_y_1_1  lead_y_lo_1_1_7  -1
    lead_y_1_1  lead_y_up_1_1_8  1
    lead_y_1_1  lead_y_lo_1_1_8  -1
    lead_y_1_1  lead_y_up_1_1_9  1
    lead_y_1_1  lead_y_lo_1_1_9  -1
    lead_y_1_1  lead_y_up_1_1_10  1
    lead_y_1_1  lead_y_lo_1_1_10  -1
    lead_y_1_1  lead_y_up_1_1_11  1
    lead_y_1_1  lead_y_lo_1_1_11  -1
    lead_y_1_1  sweep_0_1_1_yp_1  1
    lead_y_1_1  sweep_0_1_1_yn_1  -1
    lead_x_1_2  lead_x_up_1_2_0  1
    lead_x_1_2  lead_x_lo_1_2_0  -1
    lead_x_1_2  lead_x_up_1_2_1  1
    lead_x_1_2  lead_x_lo_1_2_1  -1
    lead_x_1_2  lead_x_up_1_2_2  1
    lead_x_1_2  lead_x_lo_1_2_2  -1
    lead_x_1_2  lead_x_up_1_2_3  1
    lead_x_1_2  lead_x_lo_1_2_3  -1
    lead_x_1_2  lead_x_up_1_2_4  1
    lead_x_1_2  lead_x_lo_1_2_4  -1
    lead_x_1_2  lead_x_up_1_2_5  1
    lead_x_1_2  lead_x_lo_1_2_5  -1
    lead_x_1_2  lead_x_up_1_2_6  1
    lead_x_1_2  lead_x_lo_1_2_6  -1
    lead_x_1_2  lead_x_up_1_2_7  1
    lead_x_1_2  lead_x_lo_1_2_7  -1
    lead_x_1_2  lead_x_up_1_2_8  1
    lead_x_1_2  lead_x_lo_1_2_8  -1
    lead_x_1_2  lead_x_up_1_2_9  1
    lead_x_1_2  lead_x_lo_1_2_9  -1
    lead_x_1_2  lead_x_up_1_2_10  1
    lead_x_1_2  lead_x_lo_1_2_10  -1
    lead_x_1_2  lead_x_up_1_2_11  1
    lead_x_1_2  lead_x_lo_1_2_11  -1
    lead_x_1_2  sweep_0_1_2_xp_1  1
    lead_x_1_2  sweep_0_1_2_xn_1  -1
    lead_y_1_2  lead_y_up_1_2_0  1
    lead_y_1_2  lead_y_lo_1_2_0  -1
    lead_y_1_2  lead_y_up_1_2_1  1
    lead_y_1_2  lead_y_lo_1_2_1  -1
    lead_y_1_2  lead_y_up_1_2_2  1
    lead_y_1_2  lead_y_lo_1_2_2  -1
    lead_y_1_2  lead_y_up_1_2_3  1
    lead_y_1_2  lead_y_lo_1_2_3  -1
    lead_y_1_2  lead_y_up_1_2_4  1
    lead_y_1_2  lead_y_lo_1_2_4  -1
    lead_y_1_2  lead_y_up_1_2_5  1
    lead_y_1_2  lead_y_lo_1_2_5  -1
    lead_y_1_2  lead_y_up_1_2_6  1
    lead_y_1_2  lead_y_lo_1_2_6  -1
    lead_y_1_2  lead_y_up_1_2_7  1
    lead_y_1_2  lead_y_lo_1_2_7  -1
    lead_y_1_2  lead_y_up_1_2_8  1
    lead_y_1_2  lead_y_lo_1_2_8  -1
    lead_y_1_2  lead_y_up_1_2_9  1
    lead_y_1_2  lead_y_lo_1_2_9  -1
    lead_y_1_2  lead_y_up_1_2_10  1
    lead_y_1_2  lead_y_lo_1_2_10  -1
    lead_y_1_2  lead_y_up_1_2_11  1
    lead_y_1_2  lead_y_lo_1_2_11  -1
    lead_y_1_2  sweep_0_1_2_yp_1  1
    lead_y_1_2  sweep_0_1_2_yn_1  -1
    lead_x_1_3  lead_x_up_1_3_0  1
    lead_x_1_3  lead_x_lo_1_3_0  -1
    lead_x_1_3  lead_x_up_1_3_1  1
    lead_x_1_3  lead_x_lo_1_3_1  -1
    lead_x_1_3  lead_x_up_1_3_2  1
    lead_x_1_3  lead_x_lo_1_3_2  -1
    lead_x_1_3  lead_x_up_1_3_3  1
    lead_x_1_3  lead_x_lo_1_3_3  -1
    lead_x_1_3  lead_x_up_1_3_4  1
    lead_x_1_3  lead_x_lo_1_3_4  -1
    lead_x_1_3  lead_x_up_1_3_5  1
    lead_x_1_3  lead_x_lo_1_3_5  -1
    lead_x_1_3  lead_x_up_1_3_6  1
    lead_x_1_3  lead_x_lo_1_3_6  -1
    lead_x_1_3  lead_x_up_1_3_7  1
    lead_x_1_3  lead_x_lo_1_3_7  -1
    lead_x_1_3  lead_x_up_1_3_8  1
    lead_x_1_3  lead_x_lo_1_3_8  -1
    lead_x_1_3  lead_x_up_1_3_9  1
    lead_x_1_3  lead_x_lo_1_3_9  -1
    lead_x_1_3  lead_x_up_1_3_10  1
    lead_x_1_3  lead_x_lo_1_3_10  -1
    lead_x_1_3  lead_x_up_1_3_11  1
    lead_x_1_3  lead_x_lo_1_3_11  -1
    lead_x_1_3  sweep_0_1_3_xp_1  1
    lead_x_1_3  sweep_0_1_3_xn_1  -1
    lead_y_1_3  lead_y_up_1_3_0  1
    lead_y_1_3  lead_y_lo_1_3_0  -1
    lead_y_1_3  lead_y_up_1_3_1  1
    lead_y_1_3  lead_y_lo_1_3_1  -1
    lead_y_1_3  lead_y_up_1_3_2  1
    lead_y_1_3  lead_y_lo_1_3_2  -1
    lead_y_1_3  lead_y_up_1_3_3  1
    lead_y_1_3  lead_y_lo_1_3_3  -1
    lead_y_1_3  lead_y_up_1_3_4  1
    lead_y_1_3  lead_y_lo_1_3_4  -1
    lead_y_1_3  lead_y_up_1_3_5  1
    lead_y_1_3  lead_y_lo_1_3_5  -1
    lead_y_1_3  lead_y_up_1_3_6  1
    lead_y_1_3  lead_y_lo_1_3_6  -1
    lead_y_1_3  lead_y_up_1_3_7  1
    lead_y_1_3  lead_y_lo_1_3_7  -1
    lead_y_1_3  lead_y_up_1_3_8  1
    lead_y_1_3  lead_y_lo_1_3_8  -1
    lead_y_1_3  lead_y_up_1_3_9  1
    lead_y_1_3  lead_y_lo_1_3_9  -1
    lead_y_1_3  lead_y_up_1_3_10  1
    lead_y_1_3  lead_y_lo_1_3_10  -1
    lead_y_1_3  lead_y_up_1_3_11  1
    lead_y_1_3  lead_y_lo_1_3_11  -1
    lead_y_1_3  sweep_0_1_3_yp_1  1
    lead_y_1_3  sweep_0_1_3_yn_1  -1
    lead_x_1_4  lead_x_up_1_4_0  1
    lead_x_1_4  lead_x_lo_1_4_0  -1
    lead_x_1_4  lead_x_up_1_4_1  1
    lead_x_1_4  lead_x_lo_1_4_1  -1
    lead_x_1_4  lead_x_up_1_4_2  1
    lead_x_1_4  lead_x_lo_1_4_2  -1
    lead_x_1_4  lead_x_up_1_4_3  1
    lead_x_1_4  lead_x_lo_1_4_3  -1
    lead_x_1_4  lead_x_up_1_4_4  1
    lead_x_1_4  lead_x_lo_1_4_4  -1
    lead_x_1_4  lead_x_up_1_4_5  1
    lead_x_1_4  lead_x_lo_1_4_5  -1
    lead_x_1_4  lead_x_up_1_4_6  1
    lead_x_1_4  lead_x_lo_1_4_6  -1
    lead_x_1_4  lead_x_up_1_4_7  1
    lead_x_1_4  lead_x_lo_1_4_7  -1
    lead_x_1_4  lead_x_up_1_4_8  1
    lead_x_1_4  lead_x_lo_1_4_8  -1
    lead_x_1_4  lead_x_up_1_4_9  1
    lead_x_1_4  lead_x_lo_1_4_9  -1
    lead_x_1_4  lead_x_up_1_4_10  1
    lead_x_1_4  lead_x_lo_1_4_10  -1
    lead_x_1_4  lead_x_up_1_4_11  1
    lead_x_1_4  lead_x_lo_1_4_11  -1
    lead_x_1_4  sweep_0_1_4_xp_1  1
    lead_x_1_4  sweep_0_1_4_xn_1  -1
    lead_y_1_4  lead_y_up_1_4_0  1
    lead_y_1_4  lead_y_lo_1_4_0  -1
    lead_y_1_4  lead_y_up_1_4_1  1
    lead_y_1_4  lead_y_lo_1_4_1  -1
    lead_y_1_4  lead_y_up_1_4_2  1
    lead_y_1_4  lead_y_lo_1_4_2  -1
    lead_y_1_4  lead_y_up_1_4_3  1
    lead_y_1_4  lead_y_lo_1_4_3  -1
    lead_y_1_4  lead_y_up_1_4_4  1
    lead_y_1_4  lead_y_lo_1_4_4  -1
    lead_y_1_4  lead_y_up_1_4_5  1
    lead_y_1_4  lead_y_lo_1_4_5  -1
    lead_y_1_4  lead_y_up_1_4_6  1
    lead_y_1_4  lead_y_lo_1_4_6  -1
    lead_y_1_4  lead_y_up_1_4_7  1
    lead_y_1_4  lead_y_lo_1_4_7  -1
    lead_y_1_4  lead_y_up_1_4_8  1
    lead_y_1_4  lead_y_lo_1_4_8  -1
    lead_y_1_4  lead_y_up_1_4_9  1
    lead_y_1_4  lead_y_lo_1_4_9  -1
    lead_y_1_4  lead_y_up_1_4_10  1
    lead_y_1_4  lead_y_lo_1_4_10  -1
    lead_y_1_4  lead_y_up_1_4_11  1
    lead_y_1_4  lead_y_lo_1_4_11  -1
    lead_y_1_4  sweep_0_1_4_yp_1  1
    lead_y_1_4  sweep_0_1_4_yn_1  -1
    lead_x_1_5  lead_x_up_1_5_0  1
    lead_x_1_5  lead_x_lo_1_5_0  -1
    lead_x_1_5  lead_x_up_1_5_1  1
    lead_x_1_5  lead_x_lo_1_5_1  -1
    lead_x_1_5  lead_x_up_1_5_2  1
    lead_x_1_5  lead_x_lo_1_5_2  -1
    lead_x_1_5  lead_x_up_1_5_3  1
    lead_x_1_5  lead_x_lo_1_5_3  -1
    lead_x_1_5  lead_x_up_1_5_4  1
    lead_x_1_5  lead_x_lo_1_5_4  -1
    lead_x_1_5  lead_x_up_1_5_5  1
    lead_x_1_5  lead_x_lo_1_5_5  -1
    lead_x_1_5  lead_x_up_1_5_6  1
    lead_x_1_5  lead_x_lo_1_5_6  -1
    lead_x_1_5  lead_x_up_1_5_7  1
    lead_x_1_5  lead_x_lo_1_5_7  -1
    lead_x_1_5  lead_x_up_1_5_8  1
    lead_x_1_5  lead_x_lo_1_5_8  -1
    lead_x_1_5  lead_x_up_1_5_9  1
    lead_x_1_5  lead_x_lo_1_5_9  -1
    lead_x_1_5  lead_x_up_1_5_10  1
    lead_x_1_5  lead_x_lo_1_5_10  -1
    lead_x_1_5  lead_x_up_1_5_11  1
    lead_x_1_5  lead_x_lo_1_5_11  -1
    lead_x_1_5  sweep_0_1_5_xp_1  1
    lead_x_1_5  sweep_0_1_5_xn_1  -1
    lead_y_1_5  lead_y_up_1_5_0  1
    lead_y_1_5  lead_y_lo_1_5_0  -1
    lead_y_1_5  lead_y_up_1_5_1  1
    lead_y_1_5  lead_y_lo_1_5_1  -1
    lead_y_1_5  lead_y_up_1_5_2  1
    lead_y_1_5  lead_y_lo_1_5_2  -1
    lead_y_1_5  lead_y_up_1_5_3  1
    lead_y_1_5  lead_y_lo_1_5_3  -1
    lead_y_1_5  lead_y_up_1_5_4  1
    lead_y_1_5  lead_y_lo_1_5_4  -1
    lead_y_1_5  lead_y_up_1_5_5  1
    lead_y_1_5  lead_y_lo_1_5_5  -1
    lead_y_1_5  lead_y_up_1_5_6  1
    lead_y_1_5  lead_y_lo_1_5_6  -1
    lead_y_1_5  lead_y_up_1_5_7  1
    lead_y_1_5  lead_y_lo_1_5_7  -1
    lead_y_1_5  lead_y_up_1_5_8  1
    lead_y_1_5  lead_y_lo_1_5_8  -1
    lead_y_1_5  lead_y_up_1_5_9  1
    lead_y_1_5  lead_y_lo_1_5_9  -1
    lead_y_1_5  lead_y_up_1_5_10  1
    lead_y_1_5  lead_y_lo_1_5_10  -1
    lead_y_1_5  lead_y_up_1_5_11  1
    lead_y_1_5  lead_y_lo_1_5_11  -1
    lead_y_1_5  sweep_0_1_5_yp_1  1
    lead_y_1_5  sweep_0_1_5_yn_1  -1
    lead_x_1_6  lead_x_up_1_6_0  1
    lead_x_1_6  lead_x_lo_1_6_0  -1
    lead_x_1_6  lead_x_up_1_6_1  1
    lead_x_1_6  lead_x_lo_1_6_1  -1
    lead_x_1_6  lead_x_up_1_6_2  1
    lead_x_1_6  lead_x_lo_1_6_2  -1
    lead_x_1_6  lead_x_up_1_6_3  1
    lead_x_1_6  lead_x_lo_1_6_3  -1
    lead_x_1_6  lead_x_up_1_6_4  1
    lead_x_1_6  lead_x_lo_1_6_4  -1
    lead_x_1_6  lead_x_up_1_6_5  1
    lead_x_1_6  lead_x_lo_1_6_5  -1
    lead_x_1_6  lead_x_up_1_6_6  1
    lead_x_1_6  lead_x_lo_1_6_6  -1
    lead_x_1_6  lead_x_up_1_6_7  1
    lead_x_1_6  lead_x_lo_1_6_7  -1
    lead_x_1_6  lead_x_up_1_6_8  1
    lead_x_1_6  lead_x_lo_1_6_8  -1
    lead_x_1_6  lead_x_up_1_6_9  1
    lead_x_1_6  lead_x_lo_1_6_9  -1
    lead_x_1_6  lead_x_up_1_6_10  1
    lead_x_1_6  lead_x_lo_1_6_10  -1
    lead_x_1_6  lead_x_up_1_6_11  1
    lead_x_1_6  lead_x_lo_1_6_11  -1
    lead_x_1_6  sweep_0_1_6_xp_1  1
    lead_x_1_6  sweep_0_1_6_xn_1  -1
    lead_y_1_6  lead_y_up_1_6_0  1
    lead_y_1_6  lead_y_lo_1_6_0  -1
    lead_y_1_6  lead_y_up_1_6_1  1
    lead_y_1_6  lead_y_lo_1_6_1  -1
    lead_y_1_6  lead_y_up_1_6_2  1
    lead_y_1_6  lead_y_lo_1_6_2  -1
    lead_y_1_6  lead_y_up_1_6_3  1
    lead_y_1_6  lead_y_lo_1_6_3  -1
    lead_y_1_6  lead_y_up_1_6_4  1
    lead_y_1_6  lead_y_lo_1_6_4  -1
    lead_y_1_6  lead_y_up_1_6_5  1
    lead_y_1_6  lead_y_lo_1_6_5  -1
    lead_y_1_6  lead_y_up_1_6_6  1
    lead_y_1_6  lead_y_lo_1_6_6  -1
    lead_y_1_6  lead_y_up_1_6_7  1
    lead_y_1_6  lead_y_lo_1_6_7  -1
    lead_y_1_6  lead_y_up_1_6_8  1
    lead_y_1_6  lead_y_lo_1_6_8  -1
    lead_y_1_6  lead_y_up_1_6_9  1
    lead_y_1_6  lead_y_lo_1_6_9  -1
    lead_y_1_6  lead_y_up_1_6_10  1
    lead_y_1_6  lead_y_lo_1_6_10  -1
    lead_y_1_6  lead_y_up_1_6_11  1
    lead_y_1_6  lead_y_lo_1_6_11  -1
    lead_y_1_6  sweep_0_1_6_yp_1  1
    lead_y_1_6  sweep_0_1_6_yn_1  -1
    lead_x_1_7  lead_x_up_1_7_0  1
    lead_x_1_7  lead_x_lo_1_7_0  -1
    lead_x_1_7  lead_x_up_1_7_1  1
    lead_x_1_7  lead_x_lo_1_7_1  -1
    lead_x_1_7  lead_x_up_1_7_2  1
    lead_x_1_7  lead_x_lo_1_7_2  -1
    lead_x_1_7  lead_x_up_1_7_3  1
    lead_x_1_7  lead_x_lo_1_7_3  -1
    lead_x_1_7  lead_x_up_1_7_4  1
    lead_x_1_7  lead_x_lo_1_7_4  -1
    lead_x_1_7  lead_x_up_1_7_5  1
    lead_x_1_7  lead_x_lo_1_7_5  -1
    lead_x_1_7  lead_x_up_1_7_6  1
    lead_x_1_7  lead_x_lo_1_7_6  -1
    lead_x_1_7  lead_x_up_1_7_7  1
    lead_x_1_7  lead_x_lo_1_7_7  -1
    lead_x_1_7  lead_x_up_1_7_8  1
    lead_x_1_7  lead_x_lo_1_7_8  -1
    lead_x_1_7  lead_x_up_1_7_9  1
    lead_x_1_7  lead_x_lo_1_7_9  -1
    lead_x_1_7  lead_x_up_1_7_10  1
    lead_x_1_7  lead_x_lo_1_7_10  -1
    lead_x_1_7  lead_x_up_1_7_11  1
    lead_x_1_7  lead_x_lo_1_7_11  -1
    lead_x_1_7  sweep_0_1_7_xp_1  1
    lead_x_1_7  sweep_0_1_7_xn_1  -1
    lead_y_1_7  lead_y_up_1_7_0  1
    lead_y_1_7  lead_y_lo_1_7_0  -1
    lead_y_1_7  lead_y_up_1_7_1  1
    lead_y_1_7  lead_y_lo_1_7_1  -1
    lead_y_1_7  lead_y_up_1_7_2  1
    lead_y_1_7  lead_y_lo_1_7_2  -1
    lead_y_1_7  lead_y_up_1_7_3  1
    lead_y_1_7  lead_y_lo_1_7_3  -1
    lead_y_1_7  lead_y_up_1_7_4  1
    lead_y_1_7  lead_y_lo_1_7_4  -1
    lead_y_1_7  lead_y_up_1_7_5  1
    lead_y_1_7  lead_y_lo_1_7_5  -1
    lead_y_1_7  lead_y_up_1_7_6  1
    lead_y_1_7  lead_y_lo_1_7_6  -1
    lead_y_1_7  lead_y_up_1_7_7  1
    lead_y_1_7  lead_y_lo_1_7_7  -1
    lead_y_1_7  lead_y_up_1_7_8  1
    lead_y_1_7  lead_y_lo_1_7_8  -1
    lead_y_1_7  lead_y_up_1_7_9  1
    lead_y_1_7  lead_y_lo_1_7_9  -1
    lead_y_1_7  lead_y_up_1_7_10  1
    lead_y_1_7  lead_y_lo_1_7_10  -1
    lead_y_1_7  lead_y_up_1_7_11  1
    lead_y_1_7  lead_y_lo_1_7_11  -1
    lead_y_1_7  sweep_0_1_7_yp_1  1
    lead_y_1_7  sweep_0_1_7_yn_1  -1
    lead_x_1_8  lead_x_up_1_8_0  1
    lead_x_1_8  lead_x_lo_1_8_0  -1
    lead_x_1_8  lead_x_up_1_8_1  1
    lead_x_1_8  lead_x_lo_1_8_1  -1
    lead_x_1_8  lead_x_up_1_8_2  1
    lead_x_1_8  lead_x_lo_1_8_2  -1
    lead_x_1_8  lead_x_up_1_8_3  1
    lead_x_1_8  lead_x_lo_1_8_3  -1
    lead_x_1_8  lead_x_up_1_8_4  1
    lead_x_1_8  lead_x_lo_1_8_4  -1
    lead_x_1_8  lead_x_up_1_8_5  1
    lead_x_1_8  lead_x_lo_1_8_5  -1
    lead_x_1_8  lead_x_up_1_8_6  1
    lead_x_1_8  lead_x_lo_1_8_6  -1
    lead_x_1_8  lead_x_up_1_8_7  1
    lead_x_1_8  lead_x_lo_1_8_7  -1
    lead_x_1_8  lead_x_up_1_8_8  1
    lead_x_1_8  lead_x_lo_1_8_8  -1
    lead_x_1_8  lead_x_up_1_8_9  1
    lead_x_1_8  lead_x_lo_1_8_9  -1
    lead_x_1_8  lead_x_up_1_8_10  1
    lead_x_1_8  lead_x_lo_1_8_10  -1
    lead_x_1_8  lead_x_up_1_8_11  1
    lead_x_1_8  lead_x_lo_1_8_11  -1
    lead_x_1_8  sweep_0_1_8_xp_1  1
    lead_x_1_8  sweep_0_1_8_xn_1  -1
    lead_y_1_8  lead_y_up_1_8_0  1
    lead_y_1_8  lead_y_lo_1_8_0  -1
    lead_y_1_8  lead_y_up_1_8_1  1
    lead_y_1_8  lead_y_lo_1_8_1  -1
    lead_y_1_8  lead_y_up_1_8_2  1
    lead_y_1_8  lead_y_lo_1_8_2  -1
    lead_y_1_8  lead_y_up_1_8_3  1
    lead_y_1_8  lead_y_lo_1_8_3  -1
    lead_y_1_8  lead_y_up_1_8_4  1
    lead_y_1_8  lead_y_lo_1_8_4  -1
    lead_y_1_8  lead_y_up_1_8_5  1
    lead_y_1_8  lead_y_lo_1_8_5  -1
    lead_y_1_8  lead_y_up_1_8_6  1
    lead_y_1_8  lead_y_lo_1_8_6  -1
    lead_y_1_8  lead_y_up_1_8_7  1
    lead_y_1_8  lead_y_lo_1_8_7  -1
    lead_y_1_8  lead_y_up_1_8_8  1
    lead_y_1_8  lead_y_lo_1_8_8  -1
    lead_y_1_8  lead_y_up_1_8_9  1
    lead_y_1_8  lead_y_lo_1_8_9  -1
    lead_y_1_8  lead_y_up_1_8_10  1
    lead_y_1_8  lead_y_lo_1_8_10  -1
    lead_y_1_8  lead_y_up_1_8_11  1
    lead_y_1_8  lead_y_lo_1_8_11  -1
    lead_y_1_8  sweep_0_1_8_yp_1  1
    lead_y_1_8  sweep_0_1_8_yn_1  -1
    lead_x_1_9  lead_x_up_1_9_0  1
    lead_x_1_9  lead_x_lo_1_9_0  -1
    lead_x_1_9  lead_x_up_1_9_1  1
    lead_x_1_9  lead_x_lo_1_9_1  -1
    lead_x_1_9  lead_x_up_1_9_2  1
    lead_x_1_9  lead_x_lo_1_9_2  -1
    lead_x_1_9  lead_x_up_1_9_3  1
    lead_x_1_9  lead_x_lo_1_9_3  -1
    lead_x_1_9  lead_x_up_1_9_4  1
    lead_x_1_9  lead_x_lo_1_9_4  -1
    lead_x_1_9  lead_x_up_1_9_5  1
    lead_x_1_9  lead_x_lo_1_9_5  -1
    lead_x_1_9  lead_x_up_1_9_6  1
    lead_x_1_9  lead_x_lo_1_9_6  -1
    lead_x_1_9  lead_x_up_1_9_7  1
    lead_x_1_9  lead_x_lo_1_9_7  -1
    lead_x_1_9  lead_x_up_1_9_8  1
    lead_x_1_9  lead_x_lo_1_9_8  -1
    lead_x_1_9  lead_x_up_1_9_9  1
    lead_x_1_9  lead_x_lo_1_9_9  -1
    lead_x_1_9  lead_x_up_1_9_10  1
    lead_x_1_9  lead_x_lo_1_9_10  -1
    lead_x_1_9  lead_x_up_1_9_11  1
    lead_x_1_9  lead_x_lo_1_9_11  -1
    lead_x_1_9  sweep_0_1_9_xp_1  1
    lead_x_1_9  sweep_0_1_9_xn_1  -1
    lead_y_1_9  lead_y_up_1_9_0  1
    lead_y_1_9  lead_y_lo_1_9_0  -1
    lead_y_1_9  lead_y_up_1_9_1  1
    lead_y_1_9  lead_y_lo_1_9_1  -1
    lead_y_1_9  lead_y_up_1_9_2  1
    lead_y_1_9  lead_y_lo_1_9_2  -1
    lead_y_1_9  lead_y_up_1_9_3  1
    lead_y_1_9  lead_y_lo_1_9_3  -1
    lead_y_1_9  lead_y_up_1_9_4  1
    lead_y_1_9  lead_y_lo_1_9_4  -1
    lead_y_1_9  lead_y_up_1_9_5  1
    lead_y_1_9  lead_y_lo_1_9_5  -1
    lead_y_1_9  lead_y_up_1_9_6  1
    lead_y_1_9  lead_y_lo_1_9_6  -1
    lead_y_1_9  lead_y_up_1_9_7  1
    lead_y_1_9  lead_y_lo_1_9_7  -1
    lead_y_1_9  lead_y_up_1_9_8  1
    lead_y_1_9  lead_y_lo_1_9_8  -1
    lead_y_1_9  lead_y_up_1_9_9  1
    lead_y_1_9  lead_y_lo_1_9_9  -1
    lead_y_1_9  lead_y_up_1_9_10  1
    lead_y_1_9  lead_y_lo_1_9_10  -1
    lead_y_1_9  lead_y_up_1_9_11  1
    lead_y_1_9  lead_y_lo_1_9_11  -1
    lead_y_1_9  sweep_0_1_9_yp_1  1
    lead_y_1_9  sweep_0_1_9_yn_1  -1
    lead_x_1_10  lead_x_up_1_10_0  1
    lead_x_1_10  lead_x_lo_1_10_0  -1
    lead_x_1_10  lead_x_up_1_10_1  1
    lead_x_1_10  lead_x_lo_1_10_1  -1
    lead_x_1_10  lead_x_up_1_10_2  1
    lead_x_1_10  lead_x_lo_1_10_2  -1
    lead_x_1_10  lead_x_up_1_10_3  1
    lead_x_1_10  lead_x_lo_1_10_3  -1
    lead_x_1_10  lead_x_up_1_10_4  1
    lead_x_1_10  lead_x_lo_1_10_4  -1
    lead_x_1_10  lead_x_up_1_10_5  1
    lead_x_1_10  lead_x_lo_1_10_5  -1
    lead_x_1_10  lead_x_up_1_10_6  1
    lead_x_1_10  lead_x_lo_1_10_6  -1
    lead_x_1_10  lead_x_up_1_10_7  1
    lead_x_1_10  lead_x_lo_1_10_7  -1
    lead_x_1_10  lead_x_up_1_10_8  1
    lead_x_1_10  lead_x_lo_1_10_8  -1
    lead_x_1_10  lead_x_up_1_10_9  1
    lead_x_1_10  lead_x_lo_1_10_9  -1
    lead_x_1_10  lead_x_up_1_10_10  1
    lead_x_1_10  lead_x_lo_1_10_10  -1
    lead_x_1_10  lead_x_up_1_10_11  1
    lead_x_1_10  lead_x_lo_1_10_11  -1
    lead_x_1_10  sweep_0_1_10_xp_1  1
    lead_x_1_10  sweep_0_1_10_xn_1  -1
    lead_y_1_10  lead_y_up_1_10_0  1
    lead_y_1_10  lead_y_lo_1_10_0  -1
    lead_y_1_10  lead_y_up_1_10_1  1
    lead_y_1_10  lead_y_lo_1_10_1  -1
    lead_y_1_10  lead_y_up_1_10_2  1
    lead_y_1_10  lead_y_lo_1_10_2  -1
    lead_y_1_10  lead_y_up_1_10_3  1
    lead_y_1_10  lead_y_lo_1_10_3  -1
    lead_y_1_10  lead_y_up_1_10_4  1
    lead_y_1_10  lead_y_lo_1_10_4  -1
    lead_y_1_10  lead_y_up_1_10_5  1
    lead_y_1_10  lead_y_lo_1_10_5  -1
    lead_y_1_10  lead_y_up_1_10_6  1
    lead_y_1_10  lead_y_lo_1_10_6  -1
    lead_y_1_10  lead_y_up_1_10_7  1
    lead_y_1_10  lead_y_lo_1_10_7  -1
    lead_y_1_10  lead_y_up_1_10_8  1
    lead_y_1_10  lead_y_lo_1_10_8  -1
    lead_y_1_10  lead_y_up_1_10_9  1
    lead_y_1_10  lead_y_lo_1_10_9  -1
    lead_y_1_10  lead_y_up_1_10_10  1
    lead_y_1_10  lead_y_lo_1_10_10  -1
    lead_y_1_10  lead_y_up_1_10_11  1
    lead_y_1_10  lead_y_lo_1_10_11  -1
    lead_y_1_10  sweep_0_1_10_yp_1  1
    lead_y_1_10  sweep_0_1_10_yn_1  -1
    lead_x_1_11  lead_x_up_1_11_0  1
    lead_x_1_11  lead_x_lo_1_11_0  -1
    lead_x_1_11  lead_x_up_1_11_1  1
    lead_x_1_11  lead_x_lo_1_11_1  -1
    lead_x_1_11  lead_x_up_1_11_2  1
    lead_x_1_11  lead_x_lo_1_11_2  -1
    lead_x_1_11  lead_x_up_1_11_3  1
    lead_x_1_11  lead_x_lo_1_11_3  -1
    lead_x_1_11  lead_x_up_1_11_4  1
    lead_x_1_11  lead_x_lo_1_11_4  -1
    lead_x_1_11  lead_x_up_1_11_5  1
    lead_x_1_11  lead_x_lo_1_11_5  -1
    lead_x_1_11  lead_x_up_1_11_6  1
    lead_x_1_11  lead_x_lo_1_11_6  -1
    lead_x_1_11  lead_x_up_1_11_7  1
    lead_x_1_11  lead_x_lo_1_11_7  -1
    lead_x_1_11  lead_x_up_1_11_8  1
    lead_x_1_11  lead_x_lo_1_11_8  -1
    lead_x_1_11  lead_x_up_1_11_9  1
    lead_x_1_11  lead_x_lo_1_11_9  -1
    lead_x_1_11  lead_x_up_1_11_10  1
    lead_x_1_11  lead_x_lo_1_11_10  -1
    lead_x_1_11  lead_x_up_1_11_11  1
    lead_x_1_11  lead_x_lo_1_11_11  -1
    lead_x_1_11  sweep_0_1_11_xp_1  1
    lead_x_1_11  sweep_0_1_11_xn_1  -1
    lead_y_1_11  lead_y_up_1_11_0  1
    lead_y_1_11  lead_y_lo_1_11_0  -1
    lead_y_1_11  lead_y_up_1_11_1  1
    lead_y_1_11  lead_y_lo_1_11_1  -1
    lead_y_1_11  lead_y_up_1_11_2  1
    lead_y_1_11  lead_y_lo_1_11_2  -1
    lead_y_1_11  lead_y_up_1_11_3  1
    lead_y_1_11  lead_y_lo_1_11_3  -1
    lead_y_1_11  lead_y_up_1_11_4  1
    lead_y_1_11  lead_y_lo_1_11_4  -1
    lead_y_1_11  lead_y_up_1_11_5  1
    lead_y_1_11  lead_y_lo_1_11_5  -1
    lead_y_1_11  lead_y_up_1_11_6  1
    lead_y_1_11  lead_y_lo_1_11_6  -1
    lead_y_1_11  lead_y_up_1_11_7  1
    lead_y_1_11  lead_y_lo_1_11_7  -1
    lead_y_1_11  lead_y_up_1_11_8  1
    lead_y_1_11  lead_y_lo_1_11_8  -1
    lead_y_1_11  lead_y_up_1_11_9  1
    lead_y_1_11  lead_y_lo_1_11_9  -1
    lead_y_1_11  lead_y_up_1_11_10  1
    lead_y_1_11  lead_y_lo_1_11_10  -1
    lead_y_1_11  lead_y_up_1_11_11  1
    lead_y_1_11  lead_y_lo_1_11_11  -1
    lead_y_1_11  sweep_0_1_11_yp_1  1
    lead_y_1_11  sweep_0_1_11_yn_1  -1
    zhead_0_0_8_6  flow_out_0_0_8  1
    zhead_0_0_8_6  flow_in_0_0_6  1
    zhead_0_0_8_6  flow_cost_0_0  -1.0471975511965974
    zhead_0_0_8_7  flow_out_0_0_8  1
    zhead_0_0_8_7  flow_in_0_0_7  1
    zhead_0_0_8_7  flow_cost_0_0  -0.5235987755982983
    zhead_0_0_8_8  flow_out_0_0_8  1
    zhead_0_0_8_8  flow_in_0_0_8  1
    zhead_0_0_8_9  flow_out_0_0_8  1
    zhead_0_0_8_9  flow_in_0_0_9  1
    zhead_0_0_8_9  flow_cost_0_0  -0.5235987755982991
    zhead_0_0_8_10  flow_out_0_0_8  1
    zhead_0_0_8_10  flow_in_0_0_10  1
    zhead_0_0_8_10  flow_cost_0_0  -1.0471975511965983
    dpsiabs_0_0  obj       0.1
    dpsiabs_0_0  flow_cost_0_0  1
    zhead_0_1_0_0  flow_out_0_1_0  1
    zhead_0_1_0_0  flow_in_0_1_0  1
    zhead_0_1_0_1  flow_out_0_1_0  1
    zhead_0_1_0_1  flow_in_0_1_1  1
    zhead_0_1_0_1  flow_cost_0_1  -0.5235987755982988
    zhead_0_1_0_2  flow_out_0_1_0  1
    zhead_0_1_0_2  flow_in_0_1_2  1
    zhead_0_1_0_2  flow_cost_0_1  -1.0471975511965976
    zhead_0_1_0_10  flow_out_0_1_0  1
    zhead_0_1_0_10  flow_in_0_1_10  1
    zhead_0_1_0_10  flow_cost_0_1  -1.0471975511965974
    zhead_0_1_0_11  flow_out_0_1_0  1
    zhead_0_1_0_11  flow_in_0_1_11  1
    zhead_0_1_0_11  flow_cost_0_1  -0.5235987755982991
    zhead_0_1_1_0  flow_out_0_1_1  1
    zhead_0_1_1_0  flow_in_0_1_0  1
    zhead_0_1_1_0  flow_cost_0_1  -0.5235987755982991
    zhead_0_1_1_1  flow_out_0_1_1  1
    zhead_0_1_1_1  flow_in_0_1_1  1
    zhead_0_1_1_2  flow_out_0_1_1  1
    zhead_0_1_1_2  flow_in_0_1_2  1
    zhead_0_1_1_2  flow_cost_0_1  -0.5235987755982988
    zhead_0_1_1_3  flow_out_0_1_1  1
    zhead_0_1_1_3  flow_in_0_1_3  1
    zhead_0_1_1_3  flow_cost_0_1  -1.0471975511965979
    zhead_0_1_1_11  flow_out_0_1_1  1
    zhead_0_1_1_11  flow_in_0_1_11  1
    zhead_0_1_1_11  flow_cost_0_1  -1.0471975511965983
    zhead_0_1_2_0  flow_out_0_1_2  1
    zhead_0_1_2_0  flow_in_0_1_0  1
    zhead_0_1_2_0  flow_cost_0_1  -1.0471975511965974
    zhead_0_1_2_1  flow_out_0_1_2  1
    zhead_0_1_2_1  flow_in_0_1_1  1
    zhead_0_1_2_1  flow_cost_0_1  -0.5235987755982991
    zhead_0_1_2_2  flow_out_0_1_2  1
    zhead_0_1_2_2  flow_in_0_1_2  1
    zhead_0_1_2_3  flow_out_0_1_2  1
    zhead_0_1_2_3  flow_in_0_1_3  1
    zhead_0_1_2_3  flow_cost_0_1  -0.5235987755982989
    zhead_0_1_2_4  flow_out_0_1_2  1
    zhead_0_1_2_4  flow_in_0_1_4  1
    zhead_0_1_2_4  flow_cost_0_1  -1.0471975511965976
    zhead_0_1_3_1  flow_out_0_1_3  1
    zhead_0_1_3_1  flow_in_0_1_1  1
    zhead_0_1_3_1  flow_cost_0_1  -1.0471975511965983
    zhead_0_1_3_2  flow_out_0_1_3  1
    zhead_0_1_3_2  flow_in_0_1_2  1
    zhead_0_1_3_2  flow_cost_0_1  -0.5235987755982991
    zhead_0_1_3_3  flow_out_0_1_3  1
    zhead_0_1_3_3  flow_in_0_1_3  1
    zhead_0_1_3_4  flow_out_0_1_3  1
    zhead_0_1_3_4  flow_in_0_1_4  1
    zhead_0_1_3_4  flow_cost_0_1  -0.5235987755982987
    zhead_0_1_3_5  flow_out_0_1_3  1
    zhead_0_1_3_5  flow_in_0_1_5  1
    zhead_0_1_3_5  flow_cost_0_1  -1.0471975511965979
    zhead_0_1_4_2  flow_out_0_1_4  1
    zhead_0_1_4_2  flow_in_0_1_2  1
    zhead_0_1_4_2  flow_cost_0_1  -1.0471975511965974
    zhead_0_1_4_3  flow_out_0_1_4  1
    zhead_0_1_4_3  flow_in_0_1_3  1
    zhead_0_1_4_3  flow_cost_0_1  -0.5235987755982983
    zhead_0_1_4_4  flow_out_0_1_4  1
    zhead_0_1_4_4  flow_in_0_1_4  1
    zhead_0_1_4_5  flow_out_0_1_4  1
    zhead_0_1_4_5  flow_in_0_1_5  1
    zhead_0_1_4_5  flow_cost_0_1  -0.5235987755982991
    zhead_0_1_4_6  flow_out_0_1_4  1
    zhead_0_1_4_6  flow_in_0_1_6  1
    zhead_0_1_4_6  flow_cost_0_1  -1.0471975511965979
    zhead_0_1_5_3  flow_out_0_1_5  1
    zhead_0_1_5_3  flow_in_0_1_3  1
    zhead_0_1_5_3  flow_cost_0_1  -1.0471975511965983
    zhead_0_1_5_4  flow_out_0_1_5  1
    zhead_0_1_5_4  flow_in_0_1_4  1
    zhead_0_1_5_4  flow_cost_0_1  -0.5235987755982991
    zhead_0_1_5_5  flow_out_0_1_5  1
    zhead_0_1_5_5  flow_in_0_1_5  1
    zhead_0_1_5_6  flow_out_0_1_5  1
    zhead_0_1_5_6  flow_in_0_1_6  1
    zhead_0_1_5_6  flow_cost_0_1  -0.5235987755982987
    zhead_0_1_5_7  flow_out_0_1_5  1
    zhead_0_1_5_7  flow_in_0_1_7  1
    zhead_0_1_5_7  flow_cost_0_1  -1.0471975511965974
    zhead_0_1_6_4  flow_out_0_1_6  1
    zhead_0_1_6_4  flow_in_0_1_4  1
    zhead_0_1_6_4  flow_cost_0_1  -1.0471975511965983
    zhead_0_1_6_5  flow_out_0_1_6  1
    zhead_0_1_6_5  flow_in_0_1_5  1
    zhead_0_1_6_5  flow_cost_0_1  -0.5235987755982983
    zhead_0_1_6_6  flow_out_0_1_6  1
    zhead_0_1_6_6  flow_in_0_1_6  1
    zhead_0_1_6_7  flow_out_0_1_6  1
    zhead_0_1_6_7  flow_in_0_1_7  1
    zhead_0_1_6_7  flow_cost_0_1  -0.5235987755982987
    zhead_0_1_6_8  flow_out_0_1_6  1
    zhead_0_1_6_8  flow_in_0_1_8  1
    zhead_0_1_6_8  flow_cost_0_1  -1.0471975511965974
    zhead_0_1_7_5  flow_out_0_1_7  1
    zhead_0_1_7_5  flow_in_0_1_5  1
    zhead_0_1_7_5  flow_cost_0_1  -1.0471975511965974
    zhead_0_1_7_6  flow_out_0_1_7  1
    zhead_0_1_7_6  flow_in_0_1_6  1
    zhead_0_1_7_6  flow_cost_0_1  -0.5235987755982983
    zhead_0_1_7_7  flow_out_0_1_7  1
    zhead_0_1_7_7  flow_in_0_1_7  1
    zhead_0_1_7_8  flow_out_0_1_7  1
    zhead_0_1_7_8  flow_in_0_1_8  1
    zhead_0_1_7_8  flow_cost_0_1  -0.5235987755982987
    zhead_0_1_7_9  flow_out_0_1_7  1
    zhead_0_1_7_9  flow_in_0_1_9  1
    zhead_0_1_7_9  flow_cost_0_1  -1.0471975511965979
    zhead_0_1_8_6  flow_out_0_1_8  1
    zhead_0_1_8_6  flow_in_0_1_6  1
    zhead_0_1_8_6  flow_cost_0_1  -1.0471975511965974
    zhead_0_1_8_7  flow_out_0_1_8  1
    zhead_0_1_8_7  flow_in_0_1_7  1
    zhead_0_1_8_7  flow_cost_0_1  -0.5235987755982983
    zhead_0_1_8_8  flow_out_0_1_8  1
    zhead_0_1_8_8  flow_in_0_1_8  1
    zhead_0_1_8_9  flow_out_0_1_8  1
    zhead_0_1_8_9  flow_in_0_1_9  1
    zhead_0_1_8_9  flow_cost_0_1  -0.5235987755982991
    zhead_0_1_8_10  flow_out_0_1_8  1
    zhead_0_1_8_10  flow_in_0_1_10  1
    zhead_0_1_8_10  flow_cost_0_1  -1.0471975511965983
    zhead_0_1_9_7  flow_out_0_1_9  1
    zhead_0_1_9_7  flow_in_0_1_7  1
    zhead_0_1_9_7  flow_cost_0_1  -1.0471975511965983
    zhead_0_1_9_8  flow_out_0_1_9  1
    zhead_0_1_9_8  flow_in_0_1_8  1
    zhead_0_1_9_8  flow_cost_0_1  -0.5235987755982991
    zhead_0_1_9_9  flow_out_0_1_9  1
    zhead_0_1_9_9  flow_in_0_1_9  1
    zhead_0_1_9_10  flow_out_0_1_9  1
    zhead_0_1_9_10  flow_in_0_1_10  1
    zhead_0_1_9_10  flow_cost_0_1  -0.5235987755982991
    zhead_0_1_9_11  flow_out_0_1_9  1
    zhead_0_1_9_11  flow_in_0_1_11  1
    zhead_0_1_9_11  flow_cost_0_1  -1.0471975511965974
    zhead_0_1_10_0  flow_out_0_1_10  1
    zhead_0_1_10_0  flow_in_0_1_0  1
    zhead_0_1_10_0  flow_cost_0_1  -1.0471975511965974
    zhead_0_1_10_8  flow_out_0_1_10  1
    zhead_0_1_10_8  flow_in_0_1_8  1
    zhead_0_1_10_8  flow_cost_0_1  -1.0471975511965983
    zhead_0_1_10_9  flow_out_0_1_10  1
    zhead_0_1_10_9  flow_in_0_1_9  1
    zhead_0_1_10_9  flow_cost_0_1  -0.5235987755982991
    zhead_0_1_10_10  flow_out_0_1_10  1
    zhead_0_1_10_10  flow_in_0_1_10  1
    zhead_0_1_10_11  flow_out_0_1_10  1
    zhead_0_1_10_11  flow_in_0_1_11  1
    zhead_0_1_10_11  flow_cost_0_1  -0.5235987755982983
    zhead_0_1_11_0  flow_out_0_1_11  1
    zhead_0_1_11_0  flow_in_0_1_0  1
    zhead_0_1_11_0  flow_cost_0_1  -0.5235987755982991
    zhead_0_1_11_1  flow_out_0_1_11  1
    zhead_0_1_11_1  flow_in_0_1_1  1
    zhead_0_1_11_1  flow_cost_0_1  -1.0471975511965983
    zhead_0_1_11_9  flow_out_0_1_11  1
    zhead_0_1_11_9  flow_in_0_1_9  1
    zhead_0_1_11_9  flow_cost_0_1  -1.0471975511965974
    zhead_0_1_11_10  flow_out_0_1_11  1
    zhead_0_1_11_10  flow_in_0_1_10  1
    zhead_0_1_11_10  flow_cost_0_1  -0.5235987755982983
    zhead_0_1_11_11  flow_out_0_1_11  1
    zhead_0_1_11_11  flow_in_0_1_11  1
    dpsiabs_0_1  obj       0.1
    dpsiabs_0_1  flow_cost_0_1  1
    zhead_0_2_0_0  flow_out_0_2_0  1
    zhead_0_2_0_0  flow_in_0_2_0  1
    zhead_0_2_0_1  flow_out_0_2_0  1
    zhead_0_2_0_1  flow_in_0_2_1  1
    zhead_0_2_0_1  flow_cost_0_2  -0.5235987755982988
    zhead_0_2_0_2  flow_out_0_2_0  1
    zhead_0_2_0_2  flow_in_0_2_2  1
    zhead_0_2_0_2  flow_cost_0_2  -1.0471975511965976
    zhead_0_2_0_10  flow_out_0_2_0  1
    zhead_0_2_0_10  flow_in_0_2_10  1
    zhead_0_2_0_10  flow_cost_0_2  -1.0471975511965974
    zhead_0_2_0_11  flow_out_0_2_0  1
    zhead_0_2_0_11  flow_in_0_2_11  1
    zhead_0_2_0_11  flow_cost_0_2  -0.5235987755982991
    zhead_0_2_1_0  flow_out_0_2_1  1
    zhead_0_2_1_0  flow_in_0_2_0  1
    zhead_0_2_1_0  flow_cost_0_2  -0.5235987755982991
    zhead_0_2_1_1  flow_out_0_2_1  1
    zhead_0_2_1_1  flow_in_0_2_1  1
    zhead_0_2_1_2  flow_out_0_2_1  1
    zhead_0_2_1_2  flow_in_0_2_2  1
    zhead_0_2_1_2  flow_cost_0_2  -0.5235987755982988
    zhead_0_2_1_3  flow_out_0_2_1  1
    zhead_0_2_1_3  flow_in_0_2_3  1
    zhead_0_2_1_3  flow_cost_0_2  -1.0471975511965979
    zhead_0_2_1_11  flow_out_0_2_1  1
    zhead_0_2_1_11  flow_in_0_2_11  1
    zhead_0_2_1_11  flow_cost_0_2  -1.0471975511965983
    zhead_0_2_2_0  flow_out_0_2_2  1
    zhead_0_2_2_0  flow_in_0_2_0  1
    zhead_0_2_2_0  flow_cost_0_2  -1.0471975511965974
    zhead_0_2_2_1  flow_out_0_2_2  1
    zhead_0_2_2_1  flow_in_0_2_1  1
    zhead_0_2_2_1  flow_cost_0_2  -0.5235987755982991
    zhead_0_2_2_2  flow_out_0_2_2  1
    zhead_0_2_2_2  flow_in_0_2_2  1
    zhead_0_2_2_3  flow_out_0_2_2  1
    zhead_0_2_2_3  flow_in_0_2_3  1
    zhead_0_2_2_3  flow_cost_0_2  -0.5235987755982989
    zhead_0_2_2_4  flow_out_0_2_2  1
    zhead_0_2_2_4  flow_in_0_2_4  1
    zhead_0_2_2_4  flow_cost_0_2  -1.0471975511965976
    zhead_0_2_3_1  flow_out_0_2_3  1
    zhead_0_2_3_1  flow_in_0_2_1  1
    zhead_0_2_3_1  flow_cost_0_2  -1.0471975511965983
    zhead_0_2_3_2  flow_out_0_2_3  1
    zhead_0_2_3_2  flow_in_0_2_2  1
    zhead_0_2_3_2  flow_cost_0_2  -0.5235987755982991
    zhead_0_2_3_3  flow_out_0_2_3  1
    zhead_0_2_3_3  flow_in_0_2_3  1
    zhead_0_2_3_4  flow_out_0_2_3  1
    zhead_0_2_3_4  flow_in_0_2_4  1
    zhead_0_2_3_4  flow_cost_0_2  -0.5235987755982987
    zhead_0_2_3_5  flow_out_0_2_3  1
    zhead_0_2_3_5  flow_in_0_2_5  1
    zhead_0_2_3_5  flow_cost_0_2  -1.0471975511965979
    zhead_0_2_4_2  flow_out_0_2_4  1
    zhead_0_2_4_2  flow_in_0_2_2  1
    zhead_0_2_4_2  flow_cost_0_2  -1.0471975511965974
    zhead_0_2_4_3  flow_out_0_2_4  1
    zhead_0_2_4_3  flow_in_0_2_3  1
    zhead_0_2_4_3  flow_cost_0_2  -0.5235987755982983
    zhead_0_2_4_4  flow_out_0_2_4  1
    zhead_0_2_4_4  flow_in_0_2_4  1
    zhead_0_2_4_5  flow_out_0_2_4  1
    zhead_0_2_4_5  flow_in_0_2_5  1
    zhead_0_2_4_5  flow_cost_0_2  -0.5235987755982991
    zhead_0_2_4_6  flow_out_0_2_4  1
    zhead_0_2_4_6  flow_in_0_2_6  1
    zhead_0_2_4_6  flow_cost_0_2  -1.0471975511965979
    zhead_0_2_5_3  flow_out_0_2_5  1
    zhead_0_2_5_3  flow_in_0_2_3  1
    zhead_0_2_5_3  flow_cost_0_2  -1.0471975511965983
    zhead_0_2_5_4  flow_out_0_2_5  1
    zhead_0_2_5_4  flow_in_0_2_4  1
    zhead_0_2_5_4  flow_cost_0_2  -0.5235987755982991
    zhead_0_2_5_5  flow_out_0_2_5  1
    zhead_0_2_5_5  flow_in_0_2_5  1
    zhead_0_2_5_6  flow_out_0_2_5  1
    zhead_0_2_5_6  flow_in_0_2_6  1
    zhead_0_2_5_6  flow_cost_0_2  -0.5235987755982987
    zhead_0_2_5_7  flow_out_0_2_5  1
    zhead_0_2_5_7  flow_in_0_2_7  1
    zhead_0_2_5_7  flow_cost_0_2  -1.0471975511965974
    zhead_0_2_6_4  flow_out_0_2_6  1
    zhead_0_2_6_4  flow_in_0_2_4  1
    zhead_0_2_6_4  flow_cost_0_2  -1.0471975511965983
    zhead_0_2_6_5  flow_out_0_2_6  1
    zhead_0_2_6_5  flow_in_0_2_5  1
    zhead_0_2_6_5  flow_cost_0_2  -0.5235987755982983
    zhead_0_2_6_6  flow_out_0_2_6  1
    zhead_0_2_6_6  flow_in_0_2_6  1
    zhead_0_2_6_7  flow_out_0_2_6  1
    zhead_0_2_6_7  flow_in_0_2_7  1
    zhead_0_2_6_7  flow_cost_0_2  -0.5235987755982987
    zhead_0_2_6_8  flow_out_0_2_6  1
    zhead_0_2_6_8  flow_in_0_2_8  1
    zhead_0_2_6_8  flow_cost_0_2  -1.0471975511965974
    zhead_0_2_7_5  flow_out_0_2_7  1
    zhead_0_2_7_5  flow_in_0_2_5  1
    zhead_0_2_7_5  flow_cost_0_2  -1.0471975511965974
    zhead_0_2_7_6  flow_out_0_2_7  1
    zhead_0_2_7_6  flow_in_0_2_6  1
    zhead_0_2_7_6  flow_cost_0_2  -0.5235987755982983
    zhead_0_2_7_7  flow_out_0_2_7  1
    zhead_0_2_7_7  flow_in_0_2_7  1
    zhead_0_2_7_8  flow_out_0_2_7  1
    zhead_0_2_7_8  flow_in_0_2_8  1
    zhead_0_2_7_8  flow_cost_0_2  -0.5235987755982987
    zhead_0_2_7_9  flow_out_0_2_7  1
    zhead_0_2_7_9  flow_in_0_2_9  1
    zhead_0_2_7_9  flow_cost_0_2  -1.0471975511965979
    zhead_0_2_8_6  flow_out_0_2_8  1
    zhead_0_2_8_6  flow_in_0_2_6  1
    zhead_0_2_8_6  flow_cost_0_2  -1.0471975511965974
    zhead_0_2_8_7  flow_out_0_2_8  1
    zhead_0_2_8_7  flow_in_0_2_7  1
    zhead_0_2_8_7  flow_cost_0_2  -0.5235987755982983
    zhead_0_2_8_8  flow_out_0_2_8  1
    zhead_0_2_8_8  flow_in_0_2_8  1
    zhead_0_2_8_9  flow_out_0_2_8  1
    zhead_0_2_8_9  flow_in_0_2_9  1
    zhead_0_2_8_9  flow_cost_0_2  -0.5235987755982991
    zhead_0_2_8_10  flow_out_0_2_8  1
    zhead_0_2_8_10  flow_in_0_2_10  1
    zhead_0_2_8_10  flow_cost_0_2  -1.0471975511965983
    zhead_0_2_9_7  flow_out_0_2_9  1
    zhead_0_2_9_7  flow_in_0_2_7  1
    zhead_0_2_9_7  flow_cost_0_2  -1.0471975511965983
    zhead_0_2_9_8  flow_out_0_2_9  1
    zhead_0_2_9_8  flow_in_0_2_8  1
    zhead_0_2_9_8  flow_cost_0_2  -0.5235987755982991
    zhead_0_2_9_9  flow_out_0_2_9  1
    zhead_0_2_9_9  flow_in_0_2_9  1
    zhead_0_2_9_10  flow_out_0_2_9  1
    zhead_0_2_9_10  flow_in_0_2_10  1
    zhead_0_2_9_10  flow_cost_0_2  -0.5235987755982991
    zhead_0_2_9_11  flow_out_0_2_9  1
    zhead_0_2_9_11  flow_in_0_2_11  1
    zhead_0_2_9_11  flow_cost_0_2  -1.0471975511965974
    zhead_0_2_10_0  flow_out_0_2_10  1
    zhead_0_2_10_0  flow_in_0_2_0  1
    zhead_0_2_10_0  flow_cost_0_2  -1.0471975511965974
    zhead_0_2_10_8  flow_out_0_2_10  1
    zhead_0_2_10_8  flow_in_0_2_8  1
    zhead_0_2_10_8  flow_cost_0_2  -1.0471975511965983
    zhead_0_2_10_9  flow_out_0_2_10  1
    zhead_0_2_10_9  flow_in_0_2_9  1
    zhead_0_2_10_9  flow_cost_0_2  -0.5235987755982991
    zhead_0_2_10_10  flow_out_0_2_10  1
    zhead_0_2_10_10  flow_in_0_2_10  1
    zhead_0_2_10_11  flow_out_0_2_10  1
    zhead_0_2_10_11  flow_in_0_2_11  1
    zhead_0_2_10_11  flow_cost_0_2  -0.5235987755982983
    zhead_0_2_11_0  flow_out_0_2_11  1
    zhead_0_2_11_0  flow_in_0_2_0  1
    zhead_0_2_11_0  flow_cost_0_2  -0.5235987755982991
    zhead_0_2_11_1  flow_out_0_2_11  1
    zhead_0_2_11_1  flow_in_0_2_1  1
    zhead_0_2_11_1  flow_cost_0_2  -1.0471975511965983
    zhead_0_2_11_9  flow_out_0_2_11  1
    zhead_0_2_11_9  flow_in_0_2_9  1
    zhead_0_2_11_9  flow_cost_0_2  -1.0471975511965974
    zhead_0_2_11_10  flow_out_0_2_11  1
    zhead_0_2_11_10  flow_in_0_2_10  1
    zhead_0_2_11_10  flow_cost_0_2  -0.5235987755982983
    zhead_0_2_11_11  flow_out_0_2_11  1
    zhead_0_2_11_11  flow_in_0_2_11  1
    dpsiabs_0_2  obj       0.1
    dpsiabs_0_2  flow_cost_0_2  1
    zhead_0_3_0_0  flow_out_0_3_0  1
    zhead_0_3_0_0  flow_in_0_3_0  1
    zhead_0_3_0_1  flow_out_0_3_0  1
    zhead_0_3_0_1  flow_in_0_3_1  1
    zhead_0_3_0_1  flow_cost_0_3  -0.5235987755982988
    zhead_0_3_0_2  flow_out_0_3_0  1
    zhead_0_3_0_2  flow_in_0_3_2  1
    zhead_0_3_0_2  flow_cost_0_3  -1.0471975511965976
    zhead_0_3_0_10  flow_out_0_3_0  1
    zhead_0_3_0_10  flow_in_0_3_10  1
    zhead_0_3_0_10  flow_cost_0_3  -1.0471975511965974
    zhead_0_3_0_11  flow_out_0_3_0  1
    zhead_0_3_0_11  flow_in_0_3_11  1
    zhead_0_3_0_11  flow_cost_0_3  -0.5235987755982991
    zhead_0_3_1_0  flow_out_0_3_1  1
    zhead_0_3_1_0  flow_in_0_3_0  1
    zhead_0_3_1_0  flow_cost_0_3  -0.5235987755982991
    zhead_0_3_1_1  flow_out_0_3_1  1
    zhead_0_3_1_1  flow_in_0_3_1  1
    zhead_0_3_1_2  flow_out_0_3_1  1
    zhead_0_3_1_2  flow_in_0_3_2  1
    zhead_0_3_1_2  flow_cost_0_3  -0.5235987755982988
    zhead_0_3_1_3  flow_out_0_3_1  1
    zhead_0_3_1_3  flow_in_0_3_3  1
    zhead_0_3_1_3  flow_cost_0_3  -1.0471975511965979
    zhead_0_3_1_11  flow_out_0_3_1  1
    zhead_0_3_1_11  flow_in_0_3_11  1
    zhead_0_3_1_11  flow_cost_0_3  -1.0471975511965983
    zhead_0_3_2_0  flow_out_0_3_2  1
    zhead_0_3_2_0  flow_in_0_3_0  1
    zhead_0_3_2_0  flow_cost_0_3  -1.0471975511965974
    zhead_0_3_2_1  flow_out_0_3_2  1
    zhead_0_3_2_1  flow_in_0_3_1  1
    zhead_0_3_2_1  flow_cost_0_3  -0.5235987755982991
    zhead_0_3_2_2  flow_out_0_3_2  1
    zhead_0_3_2_2  flow_in_0_3_2  1
    zhead_0_3_2_3  flow_out_0_3_2  1
    zhead_0_3_2_3  flow_in_0_3_3  1
    zhead_0_3_2_3  flow_cost_0_3  -0.5235987755982989
    zhead_0_3_2_4  flow_out_0_3_2  1
    zhead_0_3_2_4  flow_in_0_3_4  1
    zhead_0_3_2_4  flow_cost_0_3  -1.0471975511965976
    zhead_0_3_3_1  flow_out_0_3_3  1
    zhead_0_3_3_1  flow_in_0_3_1  1
    zhead_0_3_3_1  flow_cost_0_3  -1.0471975511965983
    zhead_0_3_3_2  flow_out_0_3_3  1
    zhead_0_3_3_2  flow_in_0_3_2  1
    zhead_0_3_3_2  flow_cost_0_3  -0.5235987755982991
    zhead_0_3_3_3  flow_out_0_3_3  1
    zhead_0_3_3_3  flow_in_0_3_3  1
    zhead_0_3_3_4  flow_out_0_3_3  1
    zhead_0_3_3_4  flow_in_0_3_4  1
    zhead_0_3_3_4  flow_cost_0_3  -0.5235987755982987
    zhead_0_3_3_5  flow_out_0_3_3  1
    zhead_0_3_3_5  flow_in_0_3_5  1
    zhead_0_3_3_5  flow_cost_0_3  -1.0471975511965979
    zhead_0_3_4_2  flow_out_0_3_4  1
    zhead_0_3_4_2  flow_in_0_3_2  1
    zhead_0_3_4_2  flow_cost_0_3  -1.0471975511965974
    zhead_0_3_4_3  flow_out_0_3_4  1
    zhead_0_3_4_3  flow_in_0_3_3  1
    zhead_0_3_4_3  flow_cost_0_3  -0.5235987755982983
    zhead_0_3_4_4  flow_out_0_3_4  1
    zhead_0_3_4_4  flow_in_0_3_4  1
    zhead_0_3_4_5  flow_out_0_3_4  1
    zhead_0_3_4_5  flow_in_0_3_5  1
    zhead_0_3_4_5  flow_cost_0_3  -0.5235987755982991
    zhead_0_3_4_6  flow_out_0_3_4  1
    zhead_0_3_4_6  flow_in_0_3_6  1
    zhead_0_3_4_6  flow_cost_0_3  -1.0471975511965979
    zhead_0_3_5_3  flow_out_0_3_5  1
    zhead_0_3_5_3  flow_in_0_3_3  1
    zhead_0_3_5_3  flow_cost_0_3  -1.0471975511965983
    zhead_0_3_5_4  flow_out_0_3_5  1
    zhead_0_3_5_4  flow_in_0_3_4  1
    zhead_0_3_5_4  flow_cost_0_3  -0.5235987755982991
    zhead_0_3_5_5  flow_out_0_3_5  1
    zhead_0_3_5_5  flow_in_0_3_5  1
    zhead_0_3_5_6  flow_out_0_3_5  1
    zhead_0_3_5_6  flow_in_0_3_6  1
    zhead_0_3_5_6  flow_cost_0_3  -0.5235987755982987
    zhead_0_3_5_7  flow_out_0_3_5  1
    zhead_0_3_5_7  flow_in_0_3_7  1
    zhead_0_3_5_7  flow_cost_0_3  -1.0471975511965974
    zhead_0_3_6_4  flow_out_0_3_6  1
    zhead_0_3_6_4  flow_in_0_3_4  1
    zhead_0_3_6_4  flow_cost_0_3  -1.0471975511965983
    zhead_0_3_6_5  flow_out_0_3_6  1
    zhead_0_3_6_5  flow_in_0_3_5  1
    zhead_0_3_6_5  flow_cost_0_3  -0.5235987755982983
    zhead_0_3_6_6  flow_out_0_3_6  1
    zhead_0_3_6_6  flow_in_0_3_6  1
    zhead_0_3_6_7  flow_out_0_3_6  1
    zhead_0_3_6_7  flow_in_0_3_7  1
    zhead_0_3_6_7  flow_cost_0_3  -0.5235987755982987
    zhead_0_3_6_8  flow_out_0_3_6  1
    zhead_0_3_6_8  flow_in_0_3_8  1
    zhead_0_3_6_8  flow_cost_0_3  -1.0471975511965974
    zhead_0_3_7_5  flow_out_0_3_7  1
    zhead_0_3_7_5  flow_in_0_3_5  1
    zhead_0_3_7_5  flow_cost_0_3  -1.0471975511965974
    zhead_0_3_7_6  flow_out_0_3_7  1
    zhead_0_3_7_6  flow_in_0_3_6  1
    zhead_0_3_7_6  flow_cost_0_3  -0.5235987755982983
    zhead_0_3_7_7  flow_out_0_3_7  1
    zhead_0_3_7_7  flow_in_0_3_7  1
    zhead_0_3_7_8  flow_out_0_3_7  1
    zhead_0_3_7_8  flow_in_0_3_8  1
    zhead_0_3_7_8  flow_cost_0_3  -0.5235987755982987
    zhead_0_3_7_9  flow_out_0_3_7  1
    zhead_0_3_7_9  flow_in_0_3_9  1
    zhead_0_3_7_9  flow_cost_0_3  -1.0471975511965979
    zhead_0_3_8_6  flow_out_0_3_8  1
    zhead_0_3_8_6  flow_in_0_3_6  1
    zhead_0_3_8_6  flow_cost_0_3  -1.0471975511965974
    zhead_0_3_8_7  flow_out_0_3_8  1
    zhead_0_3_8_7  flow_in_0_3_7  1
    zhead_0_3_8_7  flow_cost_0_3  -0.5235987755982983
    zhead_0_3_8_8  flow_out_0_3_8  1
    zhead_0_3_8_8  flow_in_0_3_8  1
    zhead_0_3_8_9  flow_out_0_3_8  1
    zhead_0_3_8_9  flow_in_0_3_9  1
    zhead_0_3_8_9  flow_cost_0_3  -0.5235987755982991
    zhead_0_3_8_10  flow_out_0_3_8  1
    zhead_0_3_8_10  flow_in_0_3_10  1
    zhead_0_3_8_10  flow_cost_0_3  -1.0471975511965983
    zhead_0_3_9_7  flow_out_0_3_9  1
    zhead_0_3_9_7  flow_in_0_3_7  1
    zhead_0_3_9_7  flow_cost_0_3  -1.0471975511965983
    zhead_0_3_9_8  flow_out_0_3_9  1
    zhead_0_3_9_8  flow_in_0_3_8  1
    zhead_0_3_9_8  flow_cost_0_3  -0.5235987755982991
    zhead_0_3_9_9  flow_out_0_3_9  1
    zhead_0_3_9_9  flow_in_0_3_9  1
    zhead_0_3_9_10  flow_out_0_3_9  1
    zhead_0_3_9_10  flow_in_0_3_10  1
    zhead_0_3_9_10  flow_cost_0_3  -0.5235987755982991
    zhead_0_3_9_11  flow_out_0_3_9  1
    zhead_0_3_9_11  flow_in_0_3_11  1
    zhead_0_3_9_11  flow_cost_0_3  -1.0471975511965974
    zhead_0_3_10_0  flow_out_0_3_10  1
    zhead_0_3_10_0  flow_in_0_3_0  1
    zhead_0_3_10_0  flow_cost_0_3  -1.0471975511965974
    zhead_0_3_10_8  flow_out_0_3_10  1
    zhead_0_3_10_8  flow_in_0_3_8  1
    zhead_0_3_10_8  flow_cost_0_3  -1.0471975511965983
    zhead_0_3_10_9  flow_out_0_3_10  1
    zhead_0_3_10_9  flow_in_0_3_9  1
    zhead_0_3_10_9  flow_cost_0_3  -0.5235987755982991
    zhead_0_3_10_10  flow_out_0_3_10  1
    zhead_0_3_10_10  flow_in_0_3_10  1
    zhead_0_3_10_11  flow_out_0_3_10  1
    zhead_0_3_10_11  flow_in_0_3_11  1
    zhead_0_3_10_11  flow_cost_0_3  -0.5235987755982983
    zhead_0_3_11_0  flow_out_0_3_11  1
    zhead_0_3_11_0  flow_in_0_3_0  1
    zhead_0_3_11_0  flow_cost_0_3  -0.5235987755982991
    zhead_0_3_11_1  flow_out_0_3_11  1
    zhead_0_3_11_1  flow_in_0_3_1  1
    zhead_0_3_11_1  flow_cost_0_3  -1.0471975511965983
    zhead_0_3_11_9  flow_out_0_3_11  1
    zhead_0_3_11_9  flow_in_0_3_9  1
    zhead_0_3_11_9  flow_cost_0_3  -1.0471975511965974
    zhead_0_3_11_10  flow_out_0_3_11  1
    zhead_0_3_11_10  flow_in_0_3_10  1
    zhead_0_3_11_10  flow_cost_0_3  -0.5235987755982983
    zhead_0_3_11_11  flow_out_0_3_11  1
    zhead_0_3_11_11  flow_in_0_3_11  1
    dpsiabs_0_3  obj       0.1
    dpsiabs_0_3  flow_cost_0_3  1
    zhead_0_4_0_0  flow_out_0_4_0  1
    zhead_0_4_0_0  flow_in_0_4_0  1
    zhead_0_4_0_1  flow_out_0_4_0  1
    zhead_0_4_0_1  flow_in_0_4_1  1
    zhead_0_4_0_1  flow_cost_0_4  -0.5235987755982988
    zhead_0_4_0_2  flow_out_0_4_0  1
    zhead_0_4_0_2  flow_in_0_4_2  1
    zhead_0_4_0_2  flow_cost_0_4  -1.0471975511965976
    zhead_0_4_0_10  flow_out_0_4_0  1
    zhead_0_4_0_10  flow_in_0_4_10  1
    zhead_0_4_0_10  flow_cost_0_4  -1.0471975511965974
    zhead_0_4_0_11  flow_out_0_4_0  1
    zhead_0_4_0_11  flow_in_0_4_11  1
    zhead_0_4_0_11  flow_cost_0_4  -0.5235987755982991
    zhead_0_4_1_0  flow_out_0_4_1  1
    zhead_0_4_1_0  flow_in_0_4_0  1
    zhead_0_4_1_0  flow_cost_0_4  -0.5235987755982991
    zhead_0_4_1_1  flow_out_0_4_1  1
    zhead_0_4_1_1  flow_in_0_4_1  1
    zhead_0_4_1_2  flow_out_0_4_1  1
    zhead_0_4_1_2  flow_in_0_4_2  1
    zhead_0_4_1_2  flow_cost_0_4  -0.5235987755982988
    zhead_0_4_1_3  flow_out_0_4_1  1
    zhead_0_4_1_3  flow_in_0_4_3  1
    zhead_0_4_1_3  flow_cost_0_4  -1.0471975511965979
    zhead_0_4_1_11  flow_out_0_4_1  1
    zhead_0_4_1_11  flow_in_0_4_11  1
    zhead_0_4_1_11  flow_cost_0_4  -1.0471975511965983
    zhead_0_4_2_0  flow_out_0_4_2  1
    zhead_0_4_2_0  flow_in_0_4_0  1
    zhead_0_4_2_0  flow_cost_0_4  -1.0471975511965974
    zhead_0_4_2_1  flow_out_0_4_2  1
    zhead_0_4_2_1  flow_in_0_4_1  1
    zhead_0_4_2_1  flow_cost_0_4  -0.5235987755982991
    zhead_0_4_2_2  flow_out_0_4_2  1
    zhead_0_4_2_2  flow_in_0_4_2  1
    zhead_0_4_2_3  flow_out_0_4_2  1
    zhead_0_4_2_3  flow_in_0_4_3  1
    zhead_0_4_2_3  flow_cost_0_4  -0.5235987755982989
    zhead_0_4_2_4  flow_out_0_4_2  1
    zhead_0_4_2_4  flow_in_0_4_4  1
    zhead_0_4_2_4  flow_cost_0_4  -1.0471975511965976
    zhead_0_4_3_1  flow_out_0_4_3  1
    zhead_0_4_3_1  flow_in_0_4_1  1
    zhead_0_4_3_1  flow_cost_0_4  -1.0471975511965983
    zhead_0_4_3_2  flow_out_0_4_3  1
    zhead_0_4_3_2  flow_in_0_4_2  1
    zhead_0_4_3_2  flow_cost_0_4  -0.5235987755982991
    zhead_0_4_3_3  flow_out_0_4_3  1
    zhead_0_4_3_3  flow_in_0_4_3  1
    zhead_0_4_3_4  flow_out_0_4_3  1
    zhead_0_4_3_4  flow_in_0_4_4  1
    zhead_0_4_3_4  flow_cost_0_4  -0.5235987755982987
    zhead_0_4_3_5  flow_out_0_4_3  1
    zhead_0_4_3_5  flow_in_0_4_5  1
    zhead_0_4_3_5  flow_cost_0_4  -1.0471975511965979
    zhead_0_4_4_2  flow_out_0_4_4  1
    zhead_0_4_4_2  flow_in_0_4_2  1
    zhead_0_4_4_2  flow_cost_0_4  -1.0471975511965974
    zhead_0_4_4_3  flow_out_0_4_4  1
    zhead_0_4_4_3  flow_in_0_4_3  1
    zhead_0_4_4_3  flow_cost_0_4  -0.5235987755982983
    zhead_0_4_4_4  flow_out_0_4_4  1
    zhead_0_4_4_4  flow_in_0_4_4  1
    zhead_0_4_4_5  flow_out_0_4_4  1
    zhead_0_4_4_5  flow_in_0_4_5  1
    zhead_0_4_4_5  flow_cost_0_4  -0.5235987755982991
    zhead_0_4_4_6  flow_out_0_4_4  1
    zhead_0_4_4_6  flow_in_0_4_6  1
    zhead_0_4_4_6  flow_cost_0_4  -1.0471975511965979
    zhead_0_4_5_3  flow_out_0_4_5  1
    zhead_0_4_5_3  flow_in_0_4_3  1
    zhead_0_4_5_3  flow_cost_0_4  -1.0471975511965983
    zhead_0_4_5_4  flow_out_0_4_5  1
    zhead_0_4_5_4  flow_in_0_4_4  1
    zhead_0_4_5_4  flow_cost_0_4  -0.5235987755982991
    zhead_0_4_5_5  flow_out_0_4_5  1
    zhead_0_4_5_5  flow_in_0_4_5  1
    zhead_0_4_5_6  flow_out_0_4_5  1
    zhead_0_4_5_6  flow_in_0_4_6  1
    zhead_0_4_5_6  flow_cost_0_4  -0.5235987755982987
    zhead_0_4_5_7  flow_out_0_4_5  1
    zhead_0_4_5_7  flow_in_0_4_7  1
    zhead_0_4_5_7  flow_cost_0_4  -1.0471975511965974
    zhead_0_4_6_4  flow_out_0_4_6  1
    zhead_0_4_6_4  flow_in_0_4_4  1
    zhead_0_4_6_4  flow_cost_0_4  -1.0471975511965983
    zhead_0_4_6_5  flow_out_0_4_6  1
    zhead_0_4_6_5  flow_in_0_4_5  1
    zhead_0_4_6_5  flow_cost_0_4  -0.5235987755982983
    zhead_0_4_6_6  flow_out_0_4_6  1
    zhead_0_4_6_6  flow_in_0_4_6  1
    zhead_0_4_6_7  flow_out_0_4_6  1
    zhead_0_4_6_7  flow_in_0_4_7  1
    zhead_0_4_6_7  flow_cost_0_4  -0.5235987755982987
    zhead_0_4_6_8  flow_out_0_4_6  1
    zhead_0_4_6_8  flow_in_0_4_8  1
    zhead_0_4_6_8  flow_cost_0_4  -1.0471975511965974
    zhead_0_4_7_5  flow_out_0_4_7  1
    zhead_0_4_7_5  flow_in_0_4_5  1
    zhead_0_4_7_5  flow_cost_0_4  -1.0471975511965974
    zhead_0_4_7_6  flow_out_0_4_7  1
    zhead_0_4_7_6  flow_in_0_4_6  1
    zhead_0_4_7_6  flow_cost_0_4  -0.5235987755982983
    zhead_0_4_7_7  flow_out_0_4_7  1
    zhead_0_4_7_7  flow_in_0_4_7  1
    zhead_0_4_7_8  flow_out_0_4_7  1
    zhead_0_4_7_8  flow_in_0_4_8  1
    zhead_0_4_7_8  flow_cost_0_4  -0.5235987755982987
    zhead_0_4_7_9  flow_out_0_4_7  1
    zhead_0_4_7_9  flow_in_0_4_9  1
    zhead_0_4_7_9  flow_cost_0_4  -1.0471975511965979
    zhead_0_4_8_6  flow_out_0_4_8  1
    zhead_0_4_8_6  flow_in_0_4_6  1
    zhead_0_4_8_6  flow_cost_0_4  -1.0471975511965974
    zhead_0_4_8_7  flow_out_0_4_8  1
    zhead_0_4_8_7  flow_in_0_4_7  1
    zhead_0_4_8_7  flow_cost_0_4  -0.5235987755982983
    zhead_0_4_8_8  flow_out_0_4_8  1
    zhead_0_4_8_8  flow_in_0_4_8  1
    zhead_0_4_8_9  flow_out_0_4_8  1
    zhead_0_4_8_9  flow_in_0_4_9  1
    zhead_0_4_8_9  flow_cost_0_4  -0.5235987755982991
    zhead_0_4_8_10  flow_out_0_4_8  1
    zhead_0_4_8_10  flow_in_0_4_10  1
    zhead_0_4_8_10  flow_cost_0_4  -1.0471975511965983
    zhead_0_4_9_7  flow_out_0_4_9  1
    zhead_0_4_9_7  flow_in_0_4_7  1
    zhead_0_4_9_7  flow_cost_0_4  -1.0471975511965983
    zhead_0_4_9_8  flow_out_0_4_9  1
    zhead_0_4_9_8  flow_in_0_4_8  1
    zhead_0_4_9_8  flow_cost_0_4  -0.5235987755982991
    zhead_0_4_9_9  flow_out_0_4_9  1
    zhead_0_4_9_9  flow_in_0_4_9  1
    zhead_0_4_9_10  flow_out_0_4_9  1
    zhead_0_4_9_10  flow_in_0_4_10  1
    zhead_0_4_9_10  flow_cost_0_4  -0.5235987755982991
    zhead_0_4_9_11  flow_out_0_4_9  1
    zhead_0_4_9_11  flow_in_0_4_11  1
    zhead_0_4_9_11  flow_cost_0_4  -1.0471975511965974
    zhead_0_4_10_0  flow_out_0_4_10  1
    zhead_0_4_10_0  flow_in_0_4_0  1
    zhead_0_4_10_0  flow_cost_0_4  -1.0471975511965974
    zhead_0_4_10_8  flow_out_0_4_10  1
    zhead_0_4_10_8  flow_in_0_4_8  1
    zhead_0_4_10_8  flow_cost_0_4  -1.0471975511965983
    zhead_0_4_10_9  flow_out_0_4_10  1
    zhead_0_4_10_9  flow_in_0_4_9  1
    zhead_0_4_10_9  flow_cost_0_4  -0.5235987755982991
    zhead_0_4_10_10  flow_out_0_4_10  1
    zhead_0_4_10_10  flow_in_0_4_10  1
    zhead_0_4_10_11  flow_out_0_4_10  1
    zhead_0_4_10_11  flow_in_0_4_11  1
    zhead_0_4_10_11  flow_cost_0_4  -0.5235987755982983
    zhead_0_4_11_0  flow_out_0_4_11  1
    zhead_0_4_11_0  flow_in_0_4_0  1
    zhead_0_4_11_0  flow_cost_0_4  -0.5235987755982991
    zhead_0_4_11_1  flow_out_0_4_11  1
    zhead_0_4_11_1  flow_in_0_4_1  1
    zhead_0_4_11_1  flow_cost_0_4  -1.0471975511965983
    zhead_0_4_11_9  flow_out_0_4_11  1
    zhead_0_4_11_9  flow_in_0_4_9  1
    zhead_0_4_11_9  flow_cost_0_4  -1.0471975511965974
    zhead_0_4_11_10  flow_out_0_4_11  1
    zhead_0_4_11_10  flow_in_0_4_10  1
    zhead_0_4_11_10  flow_cost_0_4  -0.5235987755982983
    zhead_0_4_11_11  flow_out_0_4_11  1
    zhead_0_4_11_11  flow_in_0_4_11  1
    dpsiabs_0_4  obj       0.1
    dpsiabs_0_4  flow_cost_0_4  1
    zhead_0_5_0_0  flow_out_0_5_0  1
    zhead_0_5_0_0  flow_in_0_5_0  1
    zhead_0_5_0_1  flow_out_0_5_0  1
    zhead_0_5_0_1  flow_in_0_5_1  1
    zhead_0_5_0_1  flow_cost_0_5  -0.5235987755982988
    zhead_0_5_0_2  flow_out_0_5_0  1
    zhead_0_5_0_2  flow_in_0_5_2  1
    zhead_0_5_0_2  flow_cost_0_5  -1.0471975511965976
    zhead_0_5_0_10  flow_out_0_5_0  1
    zhead_0_5_0_10  flow_in_0_5_10  1
    zhead_0_5_0_10  flow_cost_0_5  -1.0471975511965974
    zhead_0_5_0_11  flow_out_0_5_0  1
    zhead_0_5_0_11  flow_in_0_5_11  1
    zhead_0_5_0_11  flow_cost_0_5  -0.5235987755982991
    zhead_0_5_1_0  flow_out_0_5_1  1
    zhead_0_5_1_0  flow_in_0_5_0  1
    zhead_0_5_1_0  flow_cost_0_5  -0.5235987755982991
    zhead_0_5_1_1  flow_out_0_5_1  1
    zhead_0_5_1_1  flow_in_0_5_1  1
    zhead_0_5_1_2  flow_out_0_5_1  1
    zhead_0_5_1_2  flow_in_0_5_2  1
    zhead_0_5_1_2  flow_cost_0_5  -0.5235987755982988
    zhead_0_5_1_3  flow_out_0_5_1  1
    zhead_0_5_1_3  flow_in_0_5_3  1
    zhead_0_5_1_3  flow_cost_0_5  -1.0471975511965979
    zhead_0_5_1_11  flow_out_0_5_1  1
    zhead_0_5_1_11  flow_in_0_5_11  1
    zhead_0_5_1_11  flow_cost_0_5  -1.0471975511965983
    zhead_0_5_2_0  flow_out_0_5_2  1
    zhead_0_5_2_0  flow_in_0_5_0  1
    zhead_0_5_2_0  flow_cost_0_5  -1.0471975511965974
    zhead_0_5_2_1  flow_out_0_5_2  1
    zhead_0_5_2_1  flow_in_0_5_1  1
    zhead_0_5_2_1  flow_cost_0_5  -0.5235987755982991
    zhead_0_5_2_2  flow_out_0_5_2  1
    zhead_0_5_2_2  flow_in_0_5_2  1
    zhead_0_5_2_3  flow_out_0_5_2  1
    zhead_0_5_2_3  flow_in_0_5_3  1
    zhead_0_5_2_3  flow_cost_0_5  -0.5235987755982989
    zhead_0_5_2_4  flow_out_0_5_2  1
    zhead_0_5_2_4  flow_in_0_5_4  1
    zhead_0_5_2_4  flow_cost_0_5  -1.0471975511965976
    zhead_0_5_3_1  flow_out_0_5_3  1
    zhead_0_5_3_1  flow_in_0_5_1  1
    zhead_0_5_3_1  flow_cost_0_5  -1.0471975511965983
    zhead_0_5_3_2  flow_out_0_5_3  1
    zhead_0_5_3_2  flow_in_0_5_2  1
    zhead_0_5_3_2  flow_cost_0_5  -0.5235987755982991
    zhead_0_5_3_3  flow_out_0_5_3  1
    zhead_0_5_3_3  flow_in_0_5_3  1
    zhead_0_5_3_4  flow_out_0_5_3  1
    zhead_0_5_3_4  flow_in_0_5_4  1
    zhead_0_5_3_4  flow_cost_0_5  -0.5235987755982987
    zhead_0_5_3_5  flow_out_0_5_3  1
    zhead_0_5_3_5  flow_in_0_5_5  1
    zhead_0_5_3_5  flow_cost_0_5  -1.0471975511965979
    zhead_0_5_4_2  flow_out_0_5_4  1
    zhead_0_5_4_2  flow_in_0_5_2  1
    zhead_0_5_4_2  flow_cost_0_5  -1.0471975511965974
    zhead_0_5_4_3  flow_out_0_5_4  1
    zhead_0_5_4_3  flow_in_0_5_3  1
    zhead_0_5_4_3  flow_cost_0_5  -0.5235987755982983
    zhead_0_5_4_4  flow_out_0_5_4  1
    zhead_0_5_4_4  flow_in_0_5_4  1
    zhead_0_5_4_5  flow_out_0_5_4  1
    zhead_0_5_4_5  flow_in_0_5_5  1
    zhead_0_5_4_5  flow_cost_0_5  -0.5235987755982991
    zhead_0_5_4_6  flow_out_0_5_4  1
    zhead_0_5_4_6  flow_in_0_5_6  1
    zhead_0_5_4_6  flow_cost_0_5  -1.0471975511965979
    zhead_0_5_5_3  flow_out_0_5_5  1
    zhead_0_5_5_3  flow_in_0_5_3  1
    zhead_0_5_5_3  flow_cost_0_5  -1.0471975511965983
    zhead_0_5_5_4  flow_out_0_5_5  1
    zhead_0_5_5_4  flow_in_0_5_4  1
    zhead_0_5_5_4  flow_cost_0_5  -0.5235987755982991
    zhead_0_5_5_5  flow_out_0_5_5  1
    zhead_0_5_5_5  flow_in_0_5_5  1
    zhead_0_5_5_6  flow_out_0_5_5  1
    zhead_0_5_5_6  flow_in_0_5_6  1
    zhead_0_5_5_6  flow_cost_0_5  -0.5235987755982987
    zhead_0_5_5_7  flow_out_0_5_5  1
    zhead_0_5_5_7  flow_in_0_5_7  1
    zhead_0_5_5_7  flow_cost_0_5  -1.0471975511965974
    zhead_0_5_6_4  flow_out_0_5_6  1
    zhead_0_5_6_4  flow_in_0_5_4  1
    zhead_0_5_6_4  flow_cost_0_5  -1.0471975511965983
    zhead_0_5_6_5  flow_out_0_5_6  1
    zhead_0_5_6_5  flow_in_0_5_5  1
    zhead_0_5_6_5  flow_cost_0_5  -0.5235987755982983
    zhead_0_5_6_6  flow_out_0_5_6  1
    zhead_0_5_6_6  flow_in_0_5_6  1
    zhead_0_5_6_7  flow_out_0_5_6  1
    zhead_0_5_6_7  flow_in_0_5_7  1
    zhead_0_5_6_7  flow_cost_0_5  -0.5235987755982987
    zhead_0_5_6_8  flow_out_0_5_6  1
    zhead_0_5_6_8  flow_in_0_5_8  1
    zhead_0_5_6_8  flow_cost_0_5  -1.0471975511965974
    zhead_0_5_7_5  flow_out_0_5_7  1
    zhead_0_5_7_5  flow_in_0_5_5  1
    zhead_0_5_7_5  flow_cost_0_5  -1.0471975511965974
    zhead_0_5_7_6  flow_out_0_5_7  1
    zhead_0_5_7_6  flow_in_0_5_6  1
    zhead_0_5_7_6  flow_cost_0_5  -0.5235987755982983
    zhead_0_5_7_7  flow_out_0_5_7  1
    zhead_0_5_7_7  flow_in_0_5_7  1
    zhead_0_5_7_8  flow_out_0_5_7  1
    zhead_0_5_7_8  flow_in_0_5_8  1
    zhead_0_5_7_8  flow_cost_0_5  -0.5235987755982987
    zhead_0_5_7_9  flow_out_0_5_7  1
    zhead_0_5_7_9  flow_in_0_5_9  1
    zhead_0_5_7_9  flow_cost_0_5  -1.0471975511965979
    zhead_0_5_8_6  flow_out_0_5_8  1
    zhead_0_5_8_6  flow_in_0_5_6  1
    zhead_0_5_8_6  flow_cost_0_5  -1.0471975511965974
    zhead_0_5_8_7  flow_out_0_5_8  1
    zhead_0_5_8_7  flow_in_0_5_7  1
    zhead_0_5_8_7  flow_cost_0_5  -0.5235987755982983
    zhead_0_5_8_8  flow_out_0_5_8  1
    zhead_0_5_8_8  flow_in_0_5_8  1
    zhead_0_5_8_9  flow_out_0_5_8  1
    zhead_0_5_8_9  flow_in_0_5_9  1
    zhead_0_5_8_9  flow_cost_0_5  -0.5235987755982991
    zhead_0_5_8_10  flow_out_0_5_8  1
    zhead_0_5_8_10  flow_in_0_5_10  1
    zhead_0_5_8_10  flow_cost_0_5  -1.0471975511965983
    zhead_0_5_9_7  flow_out_0_5_9  1
    zhead_0_5_9_7  flow_in_0_5_7  1
    zhead_0_5_9_7  flow_cost_0_5  -1.0471975511965983
    zhead_0_5_9_8  flow_out_0_5_9  1
    zhead_0_5_9_8  flow_in_0_5_8  1
    zhead_0_5_9_8  flow_cost_0_5  -0.5235987755982991
    zhead_0_5_9_9  flow_out_0_5_9  1
    zhead_0_5_9_9  flow_in_0_5_9  1
    zhead_0_5_9_10  flow_out_0_5_9  1
    zhead_0_5_9_10  flow_in_0_5_10  1
    zhead_0_5_9_10  flow_cost_0_5  -0.5235987755982991
    zhead_0_5_9_11  flow_out_0_5_9  1
    zhead_0_5_9_11  flow_in_0_5_11  1
    zhead_0_5_9_11  flow_cost_0_5  -1.0471975511965974
    zhead_0_5_10_0  flow_out_0_5_10  1
    zhead_0_5_10_0  flow_in_0_5_0  1
    zhead_0_5_10_0  flow_cost_0_5  -1.0471975511965974
    zhead_0_5_10_8  flow_out_0_5_10  1
    zhead_0_5_10_8  flow_in_0_5_8  1
    zhead_0_5_10_8  flow_cost_0_5  -1.0471975511965983
    zhead_0_5_10_9  flow_out_0_5_10  1
    zhead_0_5_10_9  flow_in_0_5_9  1
    zhead_0_5_10_9  flow_cost_0_5  -0.5235987755982991
    zhead_0_5_10_10  flow_out_0_5_10  1
    zhead_0_5_10_10  flow_in_0_5_10  1
    zhead_0_5_10_11  flow_out_0_5_10  1
    zhead_0_5_10_11  flow_in_0_5_11  1
    zhead_0_5_10_11  flow_cost_0_5  -0.5235987755982983
    zhead_0_5_11_0  flow_out_0_5_11  1
    zhead_0_5_11_0  flow_in_0_5_0  1
    zhead_0_5_11_0  flow_cost_0_5  -0.5235987755982991
    zhead_0_5_11_1  flow_out_0_5_11  1
    zhead_0_5_11_1  flow_in_0_5_1  1
    zhead_0_5_11_1  flow_cost_0_5  -1.0471975511965983
    zhead_0_5_11_9  flow_out_0_5_11  1
    zhead_0_5_11_9  flow_in_0_5_9  1
    zhead_0_5_11_9  flow_cost_0_5  -1.0471975511965974
    zhead_0_5_11_10  flow_out_0_5_11  1
    zhead_0_5_11_10  flow_in_0_5_10  1
    zhead_0_5_11_10  flow_cost_0_5  -0.5235987755982983
    zhead_0_5_11_11  flow_out_0_5_11  1
    zhead_0_5_11_11  flow_in_0_5_11  1
    dpsiabs_0_5  obj       0.1
    dpsiabs_0_5  flow_cost_0_5  1
    zhead_0_6_0_0  flow_out_0_6_0  1
    zhead_0_6_0_0  flow_in_0_6_0  1
    zhead_0_6_0_1  flow_out_0_6_0  1
    zhead_0_6_0_1  flow_in_0_6_1  1
    zhead_0_6_0_1  flow_cost_0_6  -0.5235987755982988
    zhead_0_6_0_2  flow_out_0_6_0  1
    zhead_0_6_0_2  flow_in_0_6_2  1
    zhead_0_6_0_2  flow_cost_0_6  -1.0471975511965976
    zhead_0_6_0_10  flow_out_0_6_0  1
    zhead_0_6_0_10  flow_in_0_6_10  1
    zhead_0_6_0_10  flow_cost_0_6  -1.0471975511965974
    zhead_0_6_0_11  flow_out_0_6_0  1
    zhead_0_6_0_11  flow_in_0_6_11  1
    zhead_0_6_0_11  flow_cost_0_6  -0.5235987755982991
    zhead_0_6_1_0  flow_out_0_6_1  1
    zhead_0_6_1_0  flow_in_0_6_0  1
    zhead_0_6_1_0  flow_cost_0_6  -0.5235987755982991
    zhead_0_6_1_1  flow_out_0_6_1  1
    zhead_0_6_1_1  flow_in_0_6_1  1
    zhead_0_6_1_2  flow_out_0_6_1  1
    zhead_0_6_1_2  flow_in_0_6_2  1
    zhead_0_6_1_2  flow_cost_0_6  -0.5235987755982988
    zhead_0_6_1_3  flow_out_0_6_1  1
    zhead_0_6_1_3  flow_in_0_6_3  1
    zhead_0_6_1_3  flow_cost_0_6  -1.0471975511965979
    zhead_0_6_1_11  flow_out_0_6_1  1
    zhead_0_6_1_11  flow_in_0_6_11  1
    zhead_0_6_1_11  flow_cost_0_6  -1.0471975511965983
    zhead_0_6_2_0  flow_out_0_6_2  1
    zhead_0_6_2_0  flow_in_0_6_0  1
    zhead_0_6_2_0  flow_cost_0_6  -1.0471975511965974
    zhead_0_6_2_1  flow_out_0_6_2  1
    zhead_0_6_2_1  flow_in_0_6_1  1
    zhead_0_6_2_1  flow_cost_0_6  -0.5235987755982991
    zhead_0_6_2_2  flow_out_0_6_2  1
    zhead_0_6_2_2  flow_in_0_6_2  1
    zhead_0_6_2_3  flow_out_0_6_2  1
    zhead_0_6_2_3  flow_in_0_6_3  1
    zhead_0_6_2_3  flow_cost_0_6  -0.5235987755982989
    zhead_0_6_2_4  flow_out_0_6_2  1
    zhead_0_6_2_4  flow_in_0_6_4  1
    zhead_0_6_2_4  flow_cost_0_6  -1.0471975511965976
    zhead_0_6_3_1  flow_out_0_6_3  1
    zhead_0_6_3_1  flow_in_0_6_1  1
    zhead_0_6_3_1  flow_cost_0_6  -1.0471975511965983
    zhead_0_6_3_2  flow_out_0_6_3  1
    zhead_0_6_3_2  flow_in_0_6_2  1
    zhead_0_6_3_2  flow_cost_0_6  -0.5235987755982991
    zhead_0_6_3_3  flow_out_0_6_3  1
    zhead_0_6_3_3  flow_in_0_6_3  1
    zhead_0_6_3_4  flow_out_0_6_3  1
    zhead_0_6_3_4  flow_in_0_6_4  1
    zhead_0_6_3_4  flow_cost_0_6  -0.5235987755982987
    zhead_0_6_3_5  flow_out_0_6_3  1
    zhead_0_6_3_5  flow_in_0_6_5  1
    zhead_0_6_3_5  flow_cost_0_6  -1.0471975511965979
    zhead_0_6_4_2  flow_out_0_6_4  1
    zhead_0_6_4_2  flow_in_0_6_2  1
    zhead_0_6_4_2  flow_cost_0_6  -1.0471975511965974
    zhead_0_6_4_3  flow_out_0_6_4  1
    zhead_0_6_4_3  flow_in_0_6_3  1
    zhead_0_6_4_3  flow_cost_0_6  -0.5235987755982983
    zhead_0_6_4_4  flow_out_0_6_4  1
    zhead_0_6_4_4  flow_in_0_6_4  1
    zhead_0_6_4_5  flow_out_0_6_4  1
    zhead_0_6_4_5  flow_in_0_6_5  1
    zhead_0_6_4_5  flow_cost_0_6  -0.5235987755982991
    zhead_0_6_4_6  flow_out_0_6_4  1
    zhead_0_6_4_6  flow_in_0_6_6  1
    zhead_0_6_4_6  flow_cost_0_6  -1.0471975511965979
    zhead_0_6_5_3  flow_out_0_6_5  1
    zhead_0_6_5_3  flow_in_0_6_3  1
    zhead_0_6_5_3  flow_cost_0_6  -1.0471975511965983
    zhead_0_6_5_4  flow_out_0_6_5  1
    zhead_0_6_5_4  flow_in_0_6_4  1
    zhead_0_6_5_4  flow_cost_0_6  -0.5235987755982991
    zhead_0_6_5_5  flow_out_0_6_5  1
    zhead_0_6_5_5  flow_in_0_6_5  1
    zhead_0_6_5_6  flow_out_0_6_5  1
    zhead_0_6_5_6  flow_in_0_6_6  1
    zhead_0_6_5_6  flow_cost_0_6  -0.5235987755982987
    zhead_0_6_5_7  flow_out_0_6_5  1
    zhead_0_6_5_7  flow_in_0_6_7  1
    zhead_0_6_5_7  flow_cost_0_6  -1.0471975511965974
    zhead_0_6_6_4  flow_out_0_6_6  1
    zhead_0_6_6_4  flow_in_0_6_4  1
    zhead_0_6_6_4  flow_cost_0_6  -1.0471975511965983
    zhead_0_6_6_5  flow_out_0_6_6  1
    zhead_0_6_6_5  flow_in_0_6_5  1
    zhead_0_6_6_5  flow_cost_0_6  -0.5235987755982983
    zhead_0_6_6_6  flow_out_0_6_6  1
    zhead_0_6_6_6  flow_in_0_6_6  1
    zhead_0_6_6_7  flow_out_0_6_6  1
    zhead_0_6_6_7  flow_in_0_6_7  1
    zhead_0_6_6_7  flow_cost_0_6  -0.5235987755982987
    zhead_0_6_6_8  flow_out_0_6_6  1
    zhead_0_6_6_8  flow_in_0_6_8  1
    zhead_0_6_6_8  flow_cost_0_6  -1.0471975511965974
    zhead_0_6_7_5  flow_out_0_6_7  1
    zhead_0_6_7_5  flow_in_0_6_5  1
    zhead_0_6_7_5  flow_cost_0_6  -1.0471975511965974
    zhead_0_6_7_6  flow_out_0_6_7  1
    zhead_0_6_7_6  flow_in_0_6_6  1
    zhead_0_6_7_6  flow_cost_0_6  -0.5235987755982983
    zhead_0_6_7_7  flow_out_0_6_7  1
    zhead_0_6_7_7  flow_in_0_6_7  1
    zhead_0_6_7_8  flow_out_0_6_7  1
    zhead_0_6_7_8  flow_in_0_6_8  1
    zhead_0_6_7_8  flow_cost_0_6  -0.5235987755982987
    zhead_0_6_7_9  flow_out_0_6_7  1
    zhead_0_6_7_9  flow_in_0_6_9  1
    zhead_0_6_7_9  flow_cost_0_6  -1.0471975511965979
    zhead_0_6_8_6  flow_out_0_6_8  1
    zhead_0_6_8_6  flow_in_0_6_6  1
    zhead_0_6_8_6  flow_cost_0_6  -1.0471975511965974
    zhead_0_6_8_7  flow_out_0_6_8  1
    zhead_0_6_8_7  flow_in_0_6_7  1
    zhead_0_6_8_7  flow_cost_0_6  -0.5235987755982983
    zhead_0_6_8_8  flow_out_0_6_8  1
    zhead_0_6_8_8  flow_in_0_6_8  1
    zhead_0_6_8_9  flow_out_0_6_8  1
    zhead_0_6_8_9  flow_in_0_6_9  1
    zhead_0_6_8_9  flow_cost_0_6  -0.5235987755982991
    zhead_0_6_8_10  flow_out_0_6_8  1
    zhead_0_6_8_10  flow_in_0_6_10  1
    zhead_0_6_8_10  flow_cost_0_6  -1.0471975511965983
    zhead_0_6_9_7  flow_out_0_6_9  1
    zhead_0_6_9_7  flow_in_0_6_7  1
    zhead_0_6_9_7  flow_cost_0_6  -1.0471975511965983
    zhead_0_6_9_8  flow_out_0_6_9  1
    zhead_0_6_9_8  flow_in_0_6_8  1
    zhead_0_6_9_8  flow_cost_0_6  -0.5235987755982991
    zhead_0_6_9_9  flow_out_0_6_9  1
    zhead_0_6_9_9  flow_in_0_6_9  1
    zhead_0_6_9_10  flow_out_0_6_9  1
    zhead_0_6_9_10  flow_in_0_6_10  1
    zhead_0_6_9_10  flow_cost_0_6  -0.5235987755982991
    zhead_0_6_9_11  flow_out_0_6_9  1
    zhead_0_6_9_11  flow_in_0_6_11  1
    zhead_0_6_9_11  flow_cost_0_6  -1.0471975511965974
    zhead_0_6_10_0  flow_out_0_6_10  1
    zhead_0_6_10_0  flow_in_0_6_0  1
    zhead_0_6_10_0  flow_cost_0_6  -1.0471975511965974
    zhead_0_6_10_8  flow_out_0_6_10  1
    zhead_0_6_10_8  flow_in_0_6_8  1
    zhead_0_6_10_8  flow_cost_0_6  -1.0471975511965983
    zhead_0_6_10_9  flow_out_0_6_10  1
    zhead_0_6_10_9  flow_in_0_6_9  1
    zhead_0_6_10_9  flow_cost_0_6  -0.5235987755982991
    zhead_0_6_10_10  flow_out_0_6_10  1
    zhead_0_6_10_10  flow_in_0_6_10  1
    zhead_0_6_10_11  flow_out_0_6_10  1
    zhead_0_6_10_11  flow_in_0_6_11  1
    zhead_0_6_10_11  flow_cost_0_6  -0.5235987755982983
    zhead_0_6_11_0  flow_out_0_6_11  1
    zhead_0_6_11_0  flow_in_0_6_0  1
    zhead_0_6_11_0  flow_cost_0_6  -0.5235987755982991
    zhead_0_6_11_1  flow_out_0_6_11  1
    zhead_0_6_11_1  flow_in_0_6_1  1
    zhead_0_6_11_1  flow_cost_0_6  -1.0471975511965983
    zhead_0_6_11_9  flow_out_0_6_11  1
    zhead_0_6_11_9  flow_in_0_6_9  1
    zhead_0_6_11_9  flow_cost_0_6  -1.0471975511965974
    zhead_0_6_11_10  flow_out_0_6_11  1
    zhead_0_6_11_10  flow_in_0_6_10  1
    zhead_0_6_11_10  flow_cost_0_6  -0.5235987755982983
    zhead_0_6_11_11  flow_out_0_6_11  1
    zhead_0_6_11_11  flow_in_0_6_11  1
    dpsiabs_0_6  obj       0.1
    dpsiabs_0_6  flow_cost_0_6  1
    zhead_0_7_0_0  flow_out_0_7_0  1
    zhead_0_7_0_0  flow_in_0_7_0  1
    zhead_0_7_0_1  flow_out_0_7_0  1
    zhead_0_7_0_1  flow_in_0_7_1  1
    zhead_0_7_0_1  flow_cost_0_7  -0.5235987755982988
    zhead_0_7_0_2  flow_out_0_7_0  1
    zhead_0_7_0_2  flow_in_0_7_2  1
    zhead_0_7_0_2  flow_cost_0_7  -1.0471975511965976
    zhead_0_7_0_10  flow_out_0_7_0  1
    zhead_0_7_0_10  flow_in_0_7_10  1
    zhead_0_7_0_10  flow_cost_0_7  -1.0471975511965974
    zhead_0_7_0_11  flow_out_0_7_0  1
    zhead_0_7_0_11  flow_in_0_7_11  1
    zhead_0_7_0_11  flow_cost_0_7  -0.5235987755982991
    zhead_0_7_1_0  flow_out_0_7_1  1
    zhead_0_7_1_0  flow_in_0_7_0  1
    zhead_0_7_1_0  flow_cost_0_7  -0.5235987755982991
    zhead_0_7_1_1  flow_out_0_7_1  1
    zhead_0_7_1_1  flow_in_0_7_1  1
    zhead_0_7_1_2  flow_out_0_7_1  1
    zhead_0_7_1_2  flow_in_0_7_2  1
    zhead_0_7_1_2  flow_cost_0_7  -0.5235987755982988
    zhead_0_7_1_3  flow_out_0_7_1  1
    zhead_0_7_1_3  flow_in_0_7_3  1
    zhead_0_7_1_3  flow_cost_0_7  -1.0471975511965979
    zhead_0_7_1_11  flow_out_0_7_1  1
    zhead_0_7_1_11  flow_in_0_7_11  1
    zhead_0_7_1_11  flow_cost_0_7  -1.0471975511965983
    zhead_0_7_2_0  flow_out_0_7_2  1
    zhead_0_7_2_0  flow_in_0_7_0  1
    zhead_0_7_2_0  flow_cost_0_7  -1.0471975511965974
    zhead_0_7_2_1  flow_out_0_7_2  1
    zhead_0_7_2_1  flow_in_0_7_1  1
    zhead_0_7_2_1  flow_cost_0_7  -0.5235987755982991
    zhead_0_7_2_2  flow_out_0_7_2  1
    zhead_0_7_2_2  flow_in_0_7_2  1
    zhead_0_7_2_3  flow_out_0_7_2  1
    zhead_0_7_2_3  flow_in_0_7_3  1
    zhead_0_7_2_3  flow_cost_0_7  -0.5235987755982989
    zhead_0_7_2_4  flow_out_0_7_2  1
    zhead_0_7_2_4  flow_in_0_7_4  1
    zhead_0_7_2_4  flow_cost_0_7  -1.0471975511965976
    zhead_0_7_3_1  flow_out_0_7_3  1
    zhead_0_7_3_1  flow_in_0_7_1  1
    zhead_0_7_3_1  flow_cost_0_7  -1.0471975511965983
    zhead_0_7_3_2  flow_out_0_7_3  1
    zhead_0_7_3_2  flow_in_0_7_2  1
    zhead_0_7_3_2  flow_cost_0_7  -0.5235987755982991
    zhead_0_7_3_3  flow_out_0_7_3  1
    zhead_0_7_3_3  flow_in_0_7_3  1
    zhead_0_7_3_4  flow_out_0_7_3  1
    zhead_0_7_3_4  flow_in_0_7_4  1
    zhead_0_7_3_4  flow_cost_0_7  -0.5235987755982987
    zhead_0_7_3_5  flow_out_0_7_3  1
    zhead_0_7_3_5  flow_in_0_7_5  1
    zhead_0_7_3_5  flow_cost_0_7  -1.0471975511965979
    zhead_0_7_4_2  flow_out_0_7_4  1
    zhead_0_7_4_2  flow_in_0_7_2  1
    zhead_0_7_4_2  flow_cost_0_7  -1.0471975511965974
    zhead_0_7_4_3  flow_out_0_7_4  1
    zhead_0_7_4_3  flow_in_0_7_3  1
    zhead_0_7_4_3  flow_cost_0_7  -0.5235987755982983
    zhead_0_7_4_4  flow_out_0_7_4  1
    zhead_0_7_4_4  flow_in_0_7_4  1
    zhead_0_7_4_5  flow_out_0_7_4  1
    zhead_0_7_4_5  flow_in_0_7_5  1
    zhead_0_7_4_5  flow_cost_0_7  -0.5235987755982991
    zhead_0_7_4_6  flow_out_0_7_4  1
    zhead_0_7_4_6  flow_in_0_7_6  1
    zhead_0_7_4_6  flow_cost_0_7  -1.0471975511965979
    zhead_0_7_5_3  flow_out_0_7_5  1
    zhead_0_7_5_3  flow_in_0_7_3  1
    zhead_0_7_5_3  flow_cost_0_7  -1.0471975511965983
    zhead_0_7_5_4  flow_out_0_7_5  1
    zhead_0_7_5_4  flow_in_0_7_4  1
    zhead_0_7_5_4  flow_cost_0_7  -0.5235987755982991
    zhead_0_7_5_5  flow_out_0_7_5  1
    zhead_0_7_5_5  flow_in_0_7_5  1
    zhead_0_7_5_6  flow_out_0_7_5  1
    zhead_0_7_5_6  flow_in_0_7_6  1
    zhead_0_7_5_6  flow_cost_0_7  -0.5235987755982987
    zhead_0_7_5_7  flow_out_0_7_5  1
    zhead_0_7_5_7  flow_in_0_7_7  1
    zhead_0_7_5_7  flow_cost_0_7  -1.0471975511965974
    zhead_0_7_6_4  flow_out_0_7_6  1
    zhead_0_7_6_4  flow_in_0_7_4  1
    zhead_0_7_6_4  flow_cost_0_7  -1.0471975511965983
    zhead_0_7_6_5  flow_out_0_7_6  1
    zhead_0_7_6_5  flow_in_0_7_5  1
    zhead_0_7_6_5  flow_cost_0_7  -0.5235987755982983
    zhead_0_7_6_6  flow_out_0_7_6  1
    zhead_0_7_6_6  flow_in_0_7_6  1
    zhead_0_7_6_7  flow_out_0_7_6  1
    zhead_0_7_6_7  flow_in_0_7_7  1
    zhead_0_7_6_7  flow_cost_0_7  -0.5235987755982987
    zhead_0_7_6_8  flow_out_0_7_6  1
    zhead_0_7_6_8  flow_in_0_7_8  1
    zhead_0_7_6_8  flow_cost_0_7  -1.0471975511965974
    zhead_0_7_7_5  flow_out_0_7_7  1
    zhead_0_7_7_5  flow_in_0_7_5  1
    zhead_0_7_7_5  flow_cost_0_7  -1.0471975511965974
    zhead_0_7_7_6  flow_out_0_7_7  1
    zhead_0_7_7_6  flow_in_0_7_6  1
    zhead_0_7_7_6  flow_cost_0_7  -0.5235987755982983
    zhead_0_7_7_7  flow_out_0_7_7  1
    zhead_0_7_7_7  flow_in_0_7_7  1
    zhead_0_7_7_8  flow_out_0_7_7  1
    zhead_0_7_7_8  flow_in_0_7_8  1
    zhead_0_7_7_8  flow_cost_0_7  -0.5235987755982987
    zhead_0_7_7_9  flow_out_0_7_7  1
    zhead_0_7_7_9  flow_in_0_7_9  1
    zhead_0_7_7_9  flow_cost_0_7  -1.0471975511965979
    zhead_0_7_8_6  flow_out_0_7_8  1
    zhead_0_7_8_6  flow_in_0_7_6  1
    zhead_0_7_8_6  flow_cost_0_7  -1.0471975511965974
    zhead_0_7_8_7  flow_out_0_7_8  1
    zhead_0_7_8_7  flow_in_0_7_7  1
    zhead_0_7_8_7  flow_cost_0_7  -0.5235987755982983
    zhead_0_7_8_8  flow_out_0_7_8  1
    zhead_0_7_8_8  flow_in_0_7_8  1
    zhead_0_7_8_9  flow_out_0_7_8  1
    zhead_0_7_8_9  flow_in_0_7_9  1
    zhead_0_7_8_9  flow_cost_0_7  -0.5235987755982991
    zhead_0_7_8_10  flow_out_0_7_8  1
    zhead_0_7_8_10  flow_in_0_7_10  1
    zhead_0_7_8_10  flow_cost_0_7  -1.0471975511965983
    zhead_0_7_9_7  flow_out_0_7_9  1
    zhead_0_7_9_7  flow_in_0_7_7  1
    zhead_0_7_9_7  flow_cost_0_7  -1.0471975511965983
    zhead_0_7_9_8  flow_out_0_7_9  1
    zhead_0_7_9_8  flow_in_0_7_8  1
    zhead_0_7_9_8  flow_cost_0_7  -0.5235987755982991
    zhead_0_7_9_9  flow_out_0_7_9  1
    zhead_0_7_9_9  flow_in_0_7_9  1
    zhead_0_7_9_10  flow_out_0_7_9  1
    zhead_0_7_9_10  flow_in_0_7_10  1
    zhead_0_7_9_10  flow_cost_0_7  -0.5235987755982991
    zhead_0_7_9_11  flow_out_0_7_9  1
    zhead_0_7_9_11  flow_in_0_7_11  1
    zhead_0_7_9_11  flow_cost_0_7  -1.0471975511965974
    zhead_0_7_10_0  flow_out_0_7_10  1
    zhead_0_7_10_0  flow_in_0_7_0  1
    zhead_0_7_10_0  flow_cost_0_7  -1.0471975511965974
    zhead_0_7_10_8  flow_out_0_7_10  1
    zhead_0_7_10_8  flow_in_0_7_8  1
    zhead_0_7_10_8  flow_cost_0_7  -1.0471975511965983
    zhead_0_7_10_9  flow_out_0_7_10  1
    zhead_0_7_10_9  flow_in_0_7_9  1
    zhead_0_7_10_9  flow_cost_0_7  -0.5235987755982991
    zhead_0_7_10_10  flow_out_0_7_10  1
    zhead_0_7_10_10  flow_in_0_7_10  1
    zhead_0_7_10_11  flow_out_0_7_10  1
    zhead_0_7_10_11  flow_in_0_7_11  1
    zhead_0_7_10_11  flow_cost_0_7  -0.5235987755982983
    zhead_0_7_11_0  flow_out_0_7_11  1
    zhead_0_7_11_0  flow_in_0_7_0  1
    zhead_0_7_11_0  flow_cost_0_7  -0.5235987755982991
    zhead_0_7_11_1  flow_out_0_7_11  1
    zhead_0_7_11_1  flow_in_0_7_1  1
    zhead_0_7_11_1  flow_cost_0_7  -1.0471975511965983
    zhead_0_7_11_9  flow_out_0_7_11  1
    zhead_0_7_11_9  flow_in_0_7_9  1
    zhead_0_7_11_9  flow_cost_0_7  -1.0471975511965974
    zhead_0_7_11_10  flow_out_0_7_11  1
    zhead_0_7_11_10  flow_in_0_7_10  1
    zhead_0_7_11_10  flow_cost_0_7  -0.5235987755982983
    zhead_0_7_11_11  flow_out_0_7_11  1
    zhead_0_7_11_11  flow_in_0_7_11  1
    dpsiabs_0_7  obj       0.1
    dpsiabs_0_7  flow_cost_0_7  1
    zhead_0_8_0_0  flow_out_0_8_0  1
    zhead_0_8_0_0  flow_in_0_8_0  1
    zhead_0_8_0_1  flow_out_0_8_0  1
    zhead_0_8_0_1  flow_in_0_8_1  1
    zhead_0_8_0_1  flow_cost_0_8  -0.5235987755982988
    zhead_0_8_0_2  flow_out_0_8_0  1
    zhead_0_8_0_2  flow_in_0_8_2  1
    zhead_0_8_0_2  flow_cost_0_8  -1.0471975511965976
    zhead_0_8_0_10  flow_out_0_8_0  1
    zhead_0_8_0_10  flow_in_0_8_10  1
    zhead_0_8_0_10  flow_cost_0_8  -1.0471975511965974
    zhead_0_8_0_11  flow_out_0_8_0  1
    zhead_0_8_0_11  flow_in_0_8_11  1
    zhead_0_8_0_11  flow_cost_0_8  -0.5235987755982991
    zhead_0_8_1_0  flow_out_0_8_1  1
    zhead_0_8_1_0  flow_in_0_8_0  1
    zhead_0_8_1_0  flow_cost_0_8  -0.5235987755982991
    zhead_0_8_1_1  flow_out_0_8_1  1
    zhead_0_8_1_1  flow_in_0_8_1  1
    zhead_0_8_1_2  flow_out_0_8_1  1
    zhead_0_8_1_2  flow_in_0_8_2  1
    zhead_0_8_1_2  flow_cost_0_8  -0.5235987755982988
    zhead_0_8_1_3  flow_out_0_8_1  1
    zhead_0_8_1_3  flow_in_0_8_3  1
    zhead_0_8_1_3  flow_cost_0_8  -1.0471975511965979
    zhead_0_8_1_11  flow_out_0_8_1  1
    zhead_0_8_1_11  flow_in_0_8_11  1
    zhead_0_8_1_11  flow_cost_0_8  -1.0471975511965983
    zhead_0_8_2_0  flow_out_0_8_2  1
    zhead_0_8_2_0  flow_in_0_8_0  1
    zhead_0_8_2_0  flow_cost_0_8  -1.0471975511965974
    zhead_0_8_2_1  flow_out_0_8_2  1
    zhead_0_8_2_1  flow_in_0_8_1  1
    zhead_0_8_2_1  flow_cost_0_8  -0.5235987755982991
    zhead_0_8_2_2  flow_out_0_8_2  1
    zhead_0_8_2_2  flow_in_0_8_2  1
    zhead_0_8_2_3  flow_out_0_8_2  1
    zhead_0_8_2_3  flow_in_0_8_3  1
    zhead_0_8_2_3  flow_cost_0_8  -0.5235987755982989
    zhead_0_8_2_4  flow_out_0_8_2  1
    zhead_0_8_2_4  flow_in_0_8_4  1
    zhead_0_8_2_4  flow_cost_0_8  -1.0471975511965976
    zhead_0_8_3_1  flow_out_0_8_3  1
    zhead_0_8_3_1  flow_in_0_8_1  1
    zhead_0_8_3_1  flow_cost_0_8  -1.0471975511965983
    zhead_0_8_3_2  flow_out_0_8_3  1
    zhead_0_8_3_2  flow_in_0_8_2  1
    zhead_0_8_3_2  flow_cost_0_8  -0.5235987755982991
    zhead_0_8_3_3  flow_out_0_8_3  1
    zhead_0_8_3_3  flow_in_0_8_3  1
    zhead_0_8_3_4  flow_out_0_8_3  1
    zhead_0_8_3_4  flow_in_0_8_4  1
    zhead_0_8_3_4  flow_cost_0_8  -0.5235987755982987
    zhead_0_8_3_5  flow_out_0_8_3  1
    zhead_0_8_3_5  flow_in_0_8_5  1
    zhead_0_8_3_5  flow_cost_0_8  -1.0471975511965979
    zhead_0_8_4_2  flow_out_0_8_4  1
    zhead_0_8_4_2  flow_in_0_8_2  1
    zhead_0_8_4_2  flow_cost_0_8  -1.0471975511965974
    zhead_0_8_4_3  flow_out_0_8_4  1
    zhead_0_8_4_3  flow_in_0_8_3  1
    zhead_0_8_4_3  flow_cost_0_8  -0.5235987755982983
    zhead_0_8_4_4  flow_out_0_8_4  1
    zhead_0_8_4_4  flow_in_0_8_4  1
    zhead_0_8_4_5  flow_out_0_8_4  1
    zhead_0_8_4_5  flow_in_0_8_5  1
    zhead_0_8_4_5  flow_cost_0_8  -0.5235987755982991
    zhead_0_8_4_6  flow_out_0_8_4  1
    zhead_0_8_4_6  flow_in_0_8_6  1
    zhead_0_8_4_6  flow_cost_0_8  -1.0471975511965979
    zhead_0_8_5_3  flow_out_0_8_5  1
    zhead_0_8_5_3  flow_in_0_8_3  1
    zhead_0_8_5_3  flow_cost_0_8  -1.0471975511965983
    zhead_0_8_5_4  flow_out_0_8_5  1
    zhead_0_8_5_4  flow_in_0_8_4  1
    zhead_0_8_5_4  flow_cost_0_8  -0.5235987755982991
    zhead_0_8_5_5  flow_out_0_8_5  1
    zhead_0_8_5_5  flow_in_0_8_5  1
    zhead_0_8_5_6  flow_out_0_8_5  1
    zhead_0_8_5_6  flow_in_0_8_6  1
    zhead_0_8_5_6  flow_cost_0_8  -0.5235987755982987
    zhead_0_8_5_7  flow_out_0_8_5  1
    zhead_0_8_5_7  flow_in_0_8_7  1
    zhead_0_8_5_7  flow_cost_0_8  -1.0471975511965974
    zhead_0_8_6_4  flow_out_0_8_6  1
    zhead_0_8_6_4  flow_in_0_8_4  1
    zhead_0_8_6_4  flow_cost_0_8  -1.0471975511965983
    zhead_0_8_6_5  flow_out_0_8_6  1
    zhead_0_8_6_5  flow_in_0_8_5  1
    zhead_0_8_6_5  flow_cost_0_8  -0.5235987755982983
    zhead_0_8_6_6  flow_out_0_8_6  1
    zhead_0_8_6_6  flow_in_0_8_6  1
    zhead_0_8_6_7  flow_out_0_8_6  1
    zhead_0_8_6_7  flow_in_0_8_7  1
    zhead_0_8_6_7  flow_cost_0_8  -0.5235987755982987
    zhead_0_8_6_8  flow_out_0_8_6  1
    zhead_0_8_6_8  flow_in_0_8_8  1
    zhead_0_8_6_8  flow_cost_0_8  -1.0471975511965974
    zhead_0_8_7_5  flow_out_0_8_7  1
    zhead_0_8_7_5  flow_in_0_8_5  1
    zhead_0_8_7_5  flow_cost_0_8  -1.0471975511965974
    zhead_0_8_7_6  flow_out_0_8_7  1
    zhead_0_8_7_6  flow_in_0_8_6  1
    zhead_0_8_7_6  flow_cost_0_8  -0.5235987755982983
    zhead_0_8_7_7  flow_out_0_8_7  1
    zhead_0_8_7_7  flow_in_0_8_7  1
    zhead_0_8_7_8  flow_out_0_8_7  1
    zhead_0_8_7_8  flow_in_0_8_8  1
    zhead_0_8_7_8  flow_cost_0_8  -0.5235987755982987
    zhead_0_8_7_9  flow_out_0_8_7  1
    zhead_0_8_7_9  flow_in_0_8_9  1
    zhead_0_8_7_9  flow_cost_0_8  -1.0471975511965979
    zhead_0_8_8_6  flow_out_0_8_8  1
    zhead_0_8_8_6  flow_in_0_8_6  1
    zhead_0_8_8_6  flow_cost_0_8  -1.0471975511965974
    zhead_0_8_8_7  flow_out_0_8_8  1
    zhead_0_8_8_7  flow_in_0_8_7  1
    zhead_0_8_8_7  flow_cost_0_8  -0.5235987755982983
    zhead_0_8_8_8  flow_out_0_8_8  1
    zhead_0_8_8_8  flow_in_0_8_8  1
    zhead_0_8_8_9  flow_out_0_8_8  1
    zhead_0_8_8_9  flow_in_0_8_9  1
    zhead_0_8_8_9  flow_cost_0_8  -0.5235987755982991
    zhead_0_8_8_10  flow_out_0_8_8  1
    zhead_0_8_8_10  flow_in_0_8_10  1
    zhead_0_8_8_10  flow_cost_0_8  -1.0471975511965983
    zhead_0_8_9_7  flow_out_0_8_9  1
    zhead_0_8_9_7  flow_in_0_8_7  1
    zhead_0_8_9_7  flow_cost_0_8  -1.0471975511965983
    zhead_0_8_9_8  flow_out_0_8_9  1
    zhead_0_8_9_8  flow_in_0_8_8  1
    zhead_0_8_9_8  flow_cost_0_8  -0.5235987755982991
    zhead_0_8_9_9  flow_out_0_8_9  1
    zhead_0_8_9_9  flow_in_0_8_9  1
    zhead_0_8_9_10  flow_out_0_8_9  1
    zhead_0_8_9_10  flow_in_0_8_10  1
    zhead_0_8_9_10  flow_cost_0_8  -0.5235987755982991
    zhead_0_8_9_11  flow_out_0_8_9  1
    zhead_0_8_9_11  flow_in_0_8_11  1
    zhead_0_8_9_11  flow_cost_0_8  -1.0471975511965974
    zhead_0_8_10_0  flow_out_0_8_10  1
    zhead_0_8_10_0  flow_in_0_8_0  1
    zhead_0_8_10_0  flow_cost_0_8  -1.0471975511965974
    zhead_0_8_10_8  flow_out_0_8_10  1
    zhead_0_8_10_8  flow_in_0_8_8  1
    zhead_0_8_10_8  flow_cost_0_8  -1.0471975511965983
    zhead_0_8_10_9  flow_out_0_8_10  1
    zhead_0_8_10_9  flow_in_0_8_9  1
    zhead_0_8_10_9  flow_cost_0_8  -0.5235987755982991
    zhead_0_8_10_10  flow_out_0_8_10  1
    zhead_0_8_10_10  flow_in_0_8_10  1
    zhead_0_8_10_11  flow_out_0_8_10  1
    zhead_0_8_10_11  flow_in_0_8_11  1
    zhead_0_8_10_11  flow_cost_0_8  -0.5235987755982983
    zhead_0_8_11_0  flow_out_0_8_11  1
    zhead_0_8_11_0  flow_in_0_8_0  1
    zhead_0_8_11_0  flow_cost_0_8  -0.5235987755982991
    zhead_0_8_11_1  flow_out_0_8_11  1
    zhead_0_8_11_1  flow_in_0_8_1  1
    zhead_0_8_11_1  flow_cost_0_8  -1.0471975511965983
    zhead_0_8_11_9  flow_out_0_8_11  1
    zhead_0_8_11_9  flow_in_0_8_9  1
    zhead_0_8_11_9  flow_cost_0_8  -1.0471975511965974
    zhead_0_8_11_10  flow_out_0_8_11  1
    zhead_0_8_11_10  flow_in_0_8_10  1
    zhead_0_8_11_10  flow_cost_0_8  -0.5235987755982983
    zhead_0_8_11_11  flow_out_0_8_11  1
    zhead_0_8_11_11  flow_in_0_8_11  1
    dpsiabs_0_8  obj       0.1
    dpsiabs_0_8  flow_cost_0_8  1
    zhead_0_9_0_0  flow_out_0_9_0  1
    zhead_0_9_0_0  flow_in_0_9_0  1
    zhead_0_9_0_1  flow_out_0_9_0  1
    zhead_0_9_0_1  flow_in_0_9_1  1
    zhead_0_9_0_1  flow_cost_0_9  -0.5235987755982988
    zhead_0_9_0_2  flow_out_0_9_0  1
    zhead_0_9_0_2  flow_in_0_9_2  1
    zhead_0_9_0_2  flow_cost_0_9  -1.0471975511965976
    zhead_0_9_0_10  flow_out_0_9_0  1
    zhead_0_9_0_10  flow_in_0_9_10  1
    zhead_0_9_0_10  flow_cost_0_9  -1.0471975511965974
    zhead_0_9_0_11  flow_out_0_9_0  1
    zhead_0_9_0_11  flow_in_0_9_11  1
    zhead_0_9_0_11  flow_cost_0_9  -0.5235987755982991
    zhead_0_9_1_0  flow_out_0_9_1  1
    zhead_0_9_1_0  flow_in_0_9_0  1
    zhead_0_9_1_0  flow_cost_0_9  -0.5235987755982991
    zhead_0_9_1_1  flow_out_0_9_1  1
    zhead_0_9_1_1  flow_in_0_9_1  1
    zhead_0_9_1_2  flow_out_0_9_1  1
    zhead_0_9_1_2  flow_in_0_9_2  1
    zhead_0_9_1_2  flow_cost_0_9  -0.5235987755982988
    zhead_0_9_1_3  flow_out_0_9_1  1
    zhead_0_9_1_3  flow_in_0_9_3  1
    zhead_0_9_1_3  flow_cost_0_9  -1.0471975511965979
    zhead_0_9_1_11  flow_out_0_9_1  1
    zhead_0_9_1_11  flow_in_0_9_11  1
    zhead_0_9_1_11  flow_cost_0_9  -1.0471975511965983
    zhead_0_9_2_0  flow_out_0_9_2  1
    zhead_0_9_2_0  flow_in_0_9_0  1
    zhead_0_9_2_0  flow_cost_0_9  -1.0471975511965974
    zhead_0_9_2_1  flow_out_0_9_2  1
    zhead_0_9_2_1  flow_in_0_9_1  1
    zhead_0_9_2_1  flow_cost_0_9  -0.5235987755982991
    zhead_0_9_2_2  flow_out_0_9_2  1
    zhead_0_9_2_2  flow_in_0_9_2  1
    zhead_0_9_2_3  flow_out_0_9_2  1
    zhead_0_9_2_3  flow_in_0_9_3  1
    zhead_0_9_2_3  flow_cost_0_9  -0.5235987755982989
    zhead_0_9_2_4  flow_out_0_9_2  1
    zhead_0_9_2_4  flow_in_0_9_4  1
    zhead_0_9_2_4  flow_cost_0_9  -1.0471975511965976
    zhead_0_9_3_1  flow_out_0_9_3  1
    zhead_0_9_3_1  flow_in_0_9_1  1
    zhead_0_9_3_1  flow_cost_0_9  -1.0471975511965983
    zhead_0_9_3_2  flow_out_0_9_3  1
    zhead_0_9_3_2  flow_in_0_9_2  1
    zhead_0_9_3_2  flow_cost_0_9  -0.5235987755982991
    zhead_0_9_3_3  flow_out_0_9_3  1
    zhead_0_9_3_3  flow_in_0_9_3  1
    zhead_0_9_3_4  flow_out_0_9_3  1
    zhead_0_9_3_4  flow_in_0_9_4  1
    zhead_0_9_3_4  flow_cost_0_9  -0.5235987755982987
    zhead_0_9_3_5  flow_out_0_9_3  1
    zhead_0_9_3_5  flow_in_0_9_5  1
    zhead_0_9_3_5  flow_cost_0_9  -1.0471975511965979
    zhead_0_9_4_2  flow_out_0_9_4  1
    zhead_0_9_4_2  flow_in_0_9_2  1
    zhead_0_9_4_2  flow_cost_0_9  -1.0471975511965974
    zhead_0_9_4_3  flow_out_0_9_4  1
    zhead_0_9_4_3  flow_in_0_9_3  1
    zhead_0_9_4_3  flow_cost_0_9  -0.5235987755982983
    zhead_0_9_4_4  flow_out_0_9_4  1
    zhead_0_9_4_4  flow_in_0_9_4  1
    zhead_0_9_4_5  flow_out_0_9_4  1
    zhead_0_9_4_5  flow_in_0_9_5  1
    zhead_0_9_4_5  flow_cost_0_9  -0.5235987755982991
    zhead_0_9_4_6  flow_out_0_9_4  1
    zhead_0_9_4_6  flow_in_0_9_6  1
    zhead_0_9_4_6  flow_cost_0_9  -1.0471975511965979
    zhead_0_9_5_3  flow_out_0_9_5  1
    zhead_0_9_5_3  flow_in_0_9_3  1
    zhead_0_9_5_3  flow_cost_0_9  -1.0471975511965983
    zhead_0_9_5_4  flow_out_0_9_5  1
    zhead_0_9_5_4  flow_in_0_9_4  1
    zhead_0_9_5_4  flow_cost_0_9  -0.5235987755982991
    zhead_0_9_5_5  flow_out_0_9_5  1
    zhead_0_9_5_5  flow_in_0_9_5  1
    zhead_0_9_5_6  flow_out_0_9_5  1
    zhead_0_9_5_6  flow_in_0_9_6  1
    zhead_0_9_5_6  flow_cost_0_9  -0.5235987755982987
    zhead_0_9_5_7  flow_out_0_9_5  1
    zhead_0_9_5_7  flow_in_0_9_7  1
    zhead_0_9_5_7  flow_cost_0_9  -1.0471975511965974
    zhead_0_9_6_4  flow_out_0_9_6  1
    zhead_0_9_6_4  flow_in_0_9_4  1
    zhead_0_9_6_4  flow_cost_0_9  -1.0471975511965983
    zhead_0_9_6_5  flow_out_0_9_6  1
    zhead_0_9_6_5  flow_in_0_9_5  1
    zhead_0_9_6_5  flow_cost_0_9  -0.5235987755982983
    zhead_0_9_6_6  flow_out_0_9_6  1
    zhead_0_9_6_6  flow_in_0_9_6  1
    zhead_0_9_6_7  flow_out_0_9_6  1
    zhead_0_9_6_7  flow_in_0_9_7  1
    zhead_0_9_6_7  flow_cost_0_9  -0.5235987755982987
    zhead_0_9_6_8  flow_out_0_9_6  1
    zhead_0_9_6_8  flow_in_0_9_8  1
    zhead_0_9_6_8  flow_cost_0_9  -1.0471975511965974
    zhead_0_9_7_5  flow_out_0_9_7  1
    zhead_0_9_7_5  flow_in_0_9_5  1
    zhead_0_9_7_5  flow_cost_0_9  -1.0471975511965974
    zhead_0_9_7_6  flow_out_0_9_7  1
    zhead_0_9_7_6  flow_in_0_9_6  1
    zhead_0_9_7_6  flow_cost_0_9  -0.5235987755982983
    zhead_0_9_7_7  flow_out_0_9_7  1
    zhead_0_9_7_7  flow_in_0_9_7  1
    zhead_0_9_7_8  flow_out_0_9_7  1
    zhead_0_9_7_8  flow_in_0_9_8  1
    zhead_0_9_7_8  flow_cost_0_9  -0.5235987755982987
    zhead_0_9_7_9  flow_out_0_9_7  1
    zhead_0_9_7_9  flow_in_0_9_9  1
    zhead_0_9_7_9  flow_cost_0_9  -1.0471975511965979
    zhead_0_9_8_6  flow_out_0_9_8  1
    zhead_0_9_8_6  flow_in_0_9_6  1
    zhead_0_9_8_6  flow_cost_0_9  -1.0471975511965974
    zhead_0_9_8_7  flow_out_0_9_8  1
    zhead_0_9_8_7  flow_in_0_9_7  1
    zhead_0_9_8_7  flow_cost_0_9  -0.5235987755982983
    zhead_0_9_8_8  flow_out_0_9_8  1
    zhead_0_9_8_8  flow_in_0_9_8  1
    zhead_0_9_8_9  flow_out_0_9_8  1
    zhead_0_9_8_9  flow_in_0_9_9  1
    zhead_0_9_8_9  flow_cost_0_9  -0.5235987755982991
    zhead_0_9_8_10  flow_out_0_9_8  1
    zhead_0_9_8_10  flow_in_0_9_10  1
    zhead_0_9_8_10  flow_cost_0_9  -1.0471975511965983
    zhead_0_9_9_7  flow_out_0_9_9  1
    zhead_0_9_9_7  flow_in_0_9_7  1
    zhead_0_9_9_7  flow_cost_0_9  -1.0471975511965983
    zhead_0_9_9_8  flow_out_0_9_9  1
    zhead_0_9_9_8  flow_in_0_9_8  1
    zhead_0_9_9_8  flow_cost_0_9  -0.5235987755982991
    zhead_0_9_9_9  flow_out_0_9_9  1
    zhead_0_9_9_9  flow_in_0_9_9  1
    zhead_0_9_9_10  flow_out_0_9_9  1
    zhead_0_9_9_10  flow_in_0_9_10  1
    zhead_0_9_9_10  flow_cost_0_9  -0.5235987755982991
    zhead_0_9_9_11  flow_out_0_9_9  1
    zhead_0_9_9_11  flow_in_0_9_11  1
    zhead_0_9_9_11  flow_cost_0_9  -1.0471975511965974
    zhead_0_9_10_0  flow_out_0_9_10  1
    zhead_0_9_10_0  flow_in_0_9_0  1
    zhead_0_9_10_0  flow_cost_0_9  -1.0471975511965974
    zhead_0_9_10_8  flow_out_0_9_10  1
    zhead_0_9_10_8  flow_in_0_9_8  1
    zhead_0_9_10_8  flow_cost_0_9  -1.0471975511965983
    zhead_0_9_10_9  flow_out_0_9_10  1
    zhead_0_9_10_9  flow_in_0_9_9  1
    zhead_0_9_10_9  flow_cost_0_9  -0.5235987755982991
    zhead_0_9_10_10  flow_out_0_9_10  1
    zhead_0_9_10_10  flow_in_0_9_10  1
    zhead_0_9_10_11  flow_out_0_9_10  1
    zhead_0_9_10_11  flow_in_0_9_11  1
    zhead_0_9_10_11  flow_cost_0_9  -0.5235987755982983
    zhead_0_9_11_0  flow_out_0_9_11  1
    zhead_0_9_11_0  flow_in_0_9_0  1
    zhead_0_9_11_0  flow_cost_0_9  -0.5235987755982991
    zhead_0_9_11_1  flow_out_0_9_11  1
    zhead_0_9_11_1  flow_in_0_9_1  1
    zhead_0_9_11_1  flow_cost_0_9  -1.0471975511965983
    zhead_0_9_11_9  flow_out_0_9_11  1
    zhead_0_9_11_9  flow_in_0_9_9  1
    zhead_0_9_11_9  flow_cost_0_9  -1.0471975511965974
    zhead_0_9_11_10  flow_out_0_9_11  1
    zhead_0_9_11_10  flow_in_0_9_10  1
    zhead_0_9_11_10  flow_cost_0_9  -0.5235987755982983
    zhead_0_9_11_11  flow_out_0_9_11  1
    zhead_0_9_11_11  flow_in_0_9_11  1
    dpsiabs_0_9  obj       0.1
    dpsiabs_0_9  flow_cost_0_9  1
    zhead_0_10_0_0  flow_out_0_10_0  1
    zhead_0_10_0_0  flow_in_0_10_0  1
    zhead_0_10_0_1  flow_out_0_10_0  1
    zhead_0_10_0_1  flow_in_0_10_1  1
    zhead_0_10_0_1  flow_cost_0_10  -0.5235987755982988
    zhead_0_10_0_2  flow_out_0_10_0  1
    zhead_0_10_0_2  flow_in_0_10_2  1
    zhead_0_10_0_2  flow_cost_0_10  -1.0471975511965976
    zhead_0_10_0_10  flow_out_0_10_0  1
    zhead_0_10_0_10  flow_in_0_10_10  1
    zhead_0_10_0_10  flow_cost_0_10  -1.0471975511965974
    zhead_0_10_0_11  flow_out_0_10_0  1
    zhead_0_10_0_11  flow_in_0_10_11  1
    zhead_0_10_0_11  flow_cost_0_10  -0.5235987755982991
    zhead_0_10_1_0  flow_out_0_10_1  1
    zhead_0_10_1_0  flow_in_0_10_0  1
    zhead_0_10_1_0  flow_cost_0_10  -0.5235987755982991
    zhead_0_10_1_1  flow_out_0_10_1  1
    zhead_0_10_1_1  flow_in_0_10_1  1
    zhead_0_10_1_2  flow_out_0_10_1  1
    zhead_0_10_1_2  flow_in_0_10_2  1
    zhead_0_10_1_2  flow_cost_0_10  -0.5235987755982988
    zhead_0_10_1_3  flow_out_0_10_1  1
    zhead_0_10_1_3  flow_in_0_10_3  1
    zhead_0_10_1_3  flow_cost_0_10  -1.0471975511965979
    zhead_0_10_1_11  flow_out_0_10_1  1
    zhead_0_10_1_11  flow_in_0_10_11  1
    zhead_0_10_1_11  flow_cost_0_10  -1.0471975511965983
    zhead_0_10_2_0  flow_out_0_10_2  1
    zhead_0_10_2_0  flow_in_0_10_0  1
    zhead_0_10_2_0  flow_cost_0_10  -1.0471975511965974
    zhead_0_10_2_1  flow_out_0_10_2  1
    zhead_0_10_2_1  flow_in_0_10_1  1
    zhead_0_10_2_1  flow_cost_0_10  -0.5235987755982991
    zhead_0_10_2_2  flow_out_0_10_2  1
    zhead_0_10_2_2  flow_in_0_10_2  1
    zhead_0_10_2_3  flow_out_0_10_2  1
    zhead_0_10_2_3  flow_in_0_10_3  1
    zhead_0_10_2_3  flow_cost_0_10  -0.5235987755982989
    zhead_0_10_2_4  flow_out_0_10_2  1
    zhead_0_10_2_4  flow_in_0_10_4  1
    zhead_0_10_2_4  flow_cost_0_10  -1.0471975511965976
    zhead_0_10_3_1  flow_out_0_10_3  1
    zhead_0_10_3_1  flow_in_0_10_1  1
    zhead_0_10_3_1  flow_cost_0_10  -1.0471975511965983
    zhead_0_10_3_2  flow_out_0_10_3  1
    zhead_0_10_3_2  flow_in_0_10_2  1
    zhead_0_10_3_2  flow_cost_0_10  -0.5235987755982991
    zhead_0_10_3_3  flow_out_0_10_3  1
    zhead_0_10_3_3  flow_in_0_10_3  1
    zhead_0_10_3_4  flow_out_0_10_3  1
    zhead_0_10_3_4  flow_in_0_10_4  1
    zhead_0_10_3_4  flow_cost_0_10  -0.5235987755982987
    zhead_0_10_3_5  flow_out_0_10_3  1
    zhead_0_10_3_5  flow_in_0_10_5  1
    zhead_0_10_3_5  flow_cost_0_10  -1.0471975511965979
    zhead_0_10_4_2  flow_out_0_10_4  1
    zhead_0_10_4_2  flow_in_0_10_2  1
    zhead_0_10_4_2  flow_cost_0_10  -1.0471975511965974
    zhead_0_10_4_3  flow_out_0_10_4  1
    zhead_0_10_4_3  flow_in_0_10_3  1
    zhead_0_10_4_3  flow_cost_0_10  -0.5235987755982983
    zhead_0_10_4_4  flow_out_0_10_4  1
    zhead_0_10_4_4  flow_in_0_10_4  1
    zhead_0_10_4_5  flow_out_0_10_4  1
    zhead_0_10_4_5  flow_in_0_10_5  1
    zhead_0_10_4_5  flow_cost_0_10  -0.5235987755982991
    zhead_0_10_4_6  flow_out_0_10_4  1
    zhead_0_10_4_6  flow_in_0_10_6  1
    zhead_0_10_4_6  flow_cost_0_10  -1.0471975511965979
    zhead_0_10_5_3  flow_out_0_10_5  1
    zhead_0_10_5_3  flow_in_0_10_3  1
    zhead_0_10_5_3  flow_cost_0_10  -1.0471975511965983
    zhead_0_10_5_4  flow_out_0_10_5  1
    zhead_0_10_5_4  flow_in_0_10_4  1
    zhead_0_10_5_4  flow_cost_0_10  -0.5235987755982991
    zhead_0_10_5_5  flow_out_0_10_5  1
    zhead_0_10_5_5  flow_in_0_10_5  1
    zhead_0_10_5_6  flow_out_0_10_5  1
    zhead_0_10_5_6  flow_in_0_10_6  1
    zhead_0_10_5_6  flow_cost_0_10  -0.5235987755982987
    zhead_0_10_5_7  flow_out_0_10_5  1
    zhead_0_10_5_7  flow_in_0_10_7  1
    zhead_0_10_5_7  flow_cost_0_10  -1.0471975511965974
    zhead_0_10_6_4  flow_out_0_10_6  1
    zhead_0_10_6_4  flow_in_0_10_4  1
    zhead_0_10_6_4  flow_cost_0_10  -1.0471975511965983
    zhead_0_10_6_5  flow_out_0_10_6  1
    zhead_0_10_6_5  flow_in_0_10_5  1
    zhead_0_10_6_5  flow_cost_0_10  -0.5235987755982983
    zhead_0_10_6_6  flow_out_0_10_6  1
    zhead_0_10_6_6  flow_in_0_10_6  1
    zhead_0_10_6_7  flow_out_0_10_6  1
    zhead_0_10_6_7  flow_in_0_10_7  1
    zhead_0_10_6_7  flow_cost_0_10  -0.5235987755982987
    zhead_0_10_6_8  flow_out_0_10_6  1
    zhead_0_10_6_8  flow_in_0_10_8  1
    zhead_0_10_6_8  flow_cost_0_10  -1.0471975511965974
    zhead_0_10_7_5  flow_out_0_10_7  1
    zhead_0_10_7_5  flow_in_0_10_5  1
    zhead_0_10_7_5  flow_cost_0_10  -1.0471975511965974
    zhead_0_10_7_6  flow_out_0_10_7  1
    zhead_0_10_7_6  flow_in_0_10_6  1
    zhead_0_10_7_6  flow_cost_0_10  -0.5235987755982983
    zhead_0_10_7_7  flow_out_0_10_7  1
    zhead_0_10_7_7  flow_in_0_10_7  1
    zhead_0_10_7_8  flow_out_0_10_7  1
    zhead_0_10_7_8  flow_in_0_10_8  1
    zhead_0_10_7_8  flow_cost_0_10  -0.5235987755982987
    zhead_0_10_7_9  flow_out_0_10_7  1
    zhead_0_10_7_9  flow_in_0_10_9  1
    zhead_0_10_7_9  flow_cost_0_10  -1.0471975511965979
    zhead_0_10_8_6  flow_out_0_10_8  1
    zhead_0_10_8_6  flow_in_0_10_6  1
    zhead_0_10_8_6  flow_cost_0_10  -1.0471975511965974
    zhead_0_10_8_7  flow_out_0_10_8  1
    zhead_0_10_8_7  flow_in_0_10_7  1
    zhead_0_10_8_7  flow_cost_0_10  -0.5235987755982983
    zhead_0_10_8_8  flow_out_0_10_8  1
    zhead_0_10_8_8  flow_in_0_10_8  1
    zhead_0_10_8_9  flow_out_0_10_8  1
    zhead_0_10_8_9  flow_in_0_10_9  1
    zhead_0_10_8_9  flow_cost_0_10  -0.5235987755982991
    zhead_0_10_8_10  flow_out_0_10_8  1
    zhead_0_10_8_10  flow_in_0_10_10  1
    zhead_0_10_8_10  flow_cost_0_10  -1.0471975511965983
    zhead_0_10_9_7  flow_out_0_10_9  1
    zhead_0_10_9_7  flow_in_0_10_7  1
    zhead_0_10_9_7  flow_cost_0_10  -1.0471975511965983
    zhead_0_10_9_8  flow_out_0_10_9  1
    zhead_0_10_9_8  flow_in_0_10_8  1
    zhead_0_10_9_8  flow_cost_0_10  -0.5235987755982991
    zhead_0_10_9_9  flow_out_0_10_9  1
    zhead_0_10_9_9  flow_in_0_10_9  1
    zhead_0_10_9_10  flow_out_0_10_9  1
    zhead_0_10_9_10  flow_in_0_10_10  1
    zhead_0_10_9_10  flow_cost_0_10  -0.5235987755982991
    zhead_0_10_9_11  flow_out_0_10_9  1
    zhead_0_10_9_11  flow_in_0_10_11  1
    zhead_0_10_9_11  flow_cost_0_10  -1.0471975511965974
    zhead_0_10_10_0  flow_out_0_10_10  1
    zhead_0_10_10_0  flow_in_0_10_0  1
    zhead_0_10_10_0  flow_cost_0_10  -1.0471975511965974
    zhead_0_10_10_8  flow_out_0_10_10  1
    zhead_0_10_10_8  flow_in_0_10_8  1
    zhead_0_10_10_8  flow_cost_0_10  -1.0471975511965983
    zhead_0_10_10_9  flow_out_0_10_10  1
    zhead_0_10_10_9  flow_in_0_10_9  1
    zhead_0_10_10_9  flow_cost_0_10  -0.5235987755982991
    zhead_0_10_10_10  flow_out_0_10_10  1
    zhead_0_10_10_10  flow_in_0_10_10  1
    zhead_0_10_10_11  flow_out_0_10_10  1
    zhead_0_10_10_11  flow_in_0_10_11  1
    zhead_0_10_10_11  flow_cost_0_10  -0.5235987755982983
    zhead_0_10_11_0  flow_out_0_10_11  1
    zhead_0_10_11_0  flow_in_0_10_0  1
    zhead_0_10_11_0  flow_cost_0_10  -0.5235987755982991
    zhead_0_10_11_1  flow_out_0_10_11  1
    zhead_0_10_11_1  flow_in_0_10_1  1
    zhead_0_10_11_1  flow_cost_0_10  -1.0471975511965983
    zhead_0_10_11_9  flow_out_0_10_11  1
    zhead_0_10_11_9  flow_in_0_10_9  1
    zhead_0_10_11_9  flow_cost_0_10  -1.0471975511965974
    zhead_0_10_11_10  flow_out_0_10_11  1
    zhead_0_10_11_10  flow_in_0_10_10  1
    zhead_0_10_11_10  flow_cost_0_10  -0.5235987755982983
    zhead_0_10_11_11  flow_out_0_10_11  1
    zhead_0_10_11_11  flow_in_0_10_11  1
    dpsiabs_0_10  obj       0.1
    dpsiabs_0_10  flow_cost_0_10  1
    zhead_0_11_0_0  flow_out_0_11_0  1
    zhead_0_11_0_0  flow_in_0_11_0  1
    zhead_0_11_0_1  flow_out_0_11_0  1
    zhead_0_11_0_1  flow_in_0_11_1  1
    zhead_0_11_0_1  flow_cost_0_11  -0.5235987755982988
    zhead_0_11_0_2  flow_out_0_11_0  1
    zhead_0_11_0_2  flow_in_0_11_2  1
    zhead_0_11_0_2  flow_cost_0_11  -1.0471975511965976
    zhead_0_11_0_10  flow_out_0_11_0  1
    zhead_0_11_0_10  flow_in_0_11_10  1
    zhead_0_11_0_10  flow_cost_0_11  -1.0471975511965974
    zhead_0_11_0_11  flow_out_0_11_0  1
    zhead_0_11_0_11  flow_in_0_11_11  1
    zhead_0_11_0_11  flow_cost_0_11  -0.5235987755982991
    zhead_0_11_1_0  flow_out_0_11_1  1
    zhead_0_11_1_0  flow_in_0_11_0  1
    zhead_0_11_1_0  flow_cost_0_11  -0.5235987755982991
    zhead_0_11_1_1  flow_out_0_11_1  1
    zhead_0_11_1_1  flow_in_0_11_1  1
    zhead_0_11_1_2  flow_out_0_11_1  1
    zhead_0_11_1_2  flow_in_0_11_2  1
    zhead_0_11_1_2  flow_cost_0_11  -0.5235987755982988
    zhead_0_11_1_3  flow_out_0_11_1  1
    zhead_0_11_1_3  flow_in_0_11_3  1
    zhead_0_11_1_3  flow_cost_0_11  -1.0471975511965979
    zhead_0_11_1_11  flow_out_0_11_1  1
    zhead_0_11_1_11  flow_in_0_11_11  1
    zhead_0_11_1_11  flow_cost_0_11  -1.0471975511965983
    zhead_0_11_2_0  flow_out_0_11_2  1
    zhead_0_11_2_0  flow_in_0_11_0  1
    zhead_0_11_2_0  flow_cost_0_11  -1.0471975511965974
    zhead_0_11_2_1  flow_out_0_11_2  1
    zhead_0_11_2_1  flow_in_0_11_1  1
    zhead_0_11_2_1  flow_cost_0_11  -0.5235987755982991
    zhead_0_11_2_2  flow_out_0_11_2  1
    zhead_0_11_2_2  flow_in_0_11_2  1
    zhead_0_11_2_3  flow_out_0_11_2  1
    zhead_0_11_2_3  flow_in_0_11_3  1
    zhead_0_11_2_3  flow_cost_0_11  -0.5235987755982989
    zhead_0_11_2_4  flow_out_0_11_2  1
    zhead_0_11_2_4  flow_in_0_11_4  1
    zhead_0_11_2_4  flow_cost_0_11  -1.0471975511965976
    zhead_0_11_3_1  flow_out_0_11_3  1
    zhead_0_11_3_1  flow_in_0_11_1  1
    zhead_0_11_3_1  flow_cost_0_11  -1.0471975511965983
    zhead_0_11_3_2  flow_out_0_11_3  1
    zhead_0_11_3_2  flow_in_0_11_2  1
    zhead_0_11_3_2  flow_cost_0_11  -0.5235987755982991
    zhead_0_11_3_3  flow_out_0_11_3  1
    zhead_0_11_3_3  flow_in_0_11_3  1
    zhead_0_11_3_4  flow_out_0_11_3  1
    zhead_0_11_3_4  flow_in_0_11_4  1
    zhead_0_11_3_4  flow_cost_0_11  -0.5235987755982987
    zhead_0_11_3_5  flow_out_0_11_3  1
    zhead_0_11_3_5  flow_in_0_11_5  1
    zhead_0_11_3_5  flow_cost_0_11  -1.0471975511965979
    zhead_0_11_4_2  flow_out_0_11_4  1
    zhead_0_11_4_2  flow_in_0_11_2  1
    zhead_0_11_4_2  flow_cost_0_11  -1.0471975511965974
    zhead_0_11_4_3  flow_out_0_11_4  1
    zhead_0_11_4_3  flow_in_0_11_3  1
    zhead_0_11_4_3  flow_cost_0_11  -0.5235987755982983
    zhead_0_11_4_4  flow_out_0_11_4  1
    zhead_0_11_4_4  flow_in_0_11_4  1
    zhead_0_11_4_5  flow_out_0_11_4  1
    zhead_0_11_4_5  flow_in_0_11_5  1
    zhead_0_11_4_5  flow_cost_0_11  -0.5235987755982991
    zhead_0_11_4_6  flow_out_0_11_4  1
    zhead_0_11_4_6  flow_in_0_11_6  1
    zhead_0_11_4_6  flow_cost_0_11  -1.0471975511965979
    zhead_0_11_5_3  flow_out_0_11_5  1
    zhead_0_11_5_3  flow_in_0_11_3  1
    zhead_0_11_5_3  flow_cost_0_11  -1.0471975511965983
    zhead_0_11_5_4  flow_out_0_11_5  1
    zhead_0_11_5_4  flow_in_0_11_4  1
    zhead_0_11_5_4  flow_cost_0_11  -0.5235987755982991
    zhead_0_11_5_5  flow_out_0_11_5  1
    zhead_0_11_5_5  flow_in_0_11_5  1
    zhead_0_11_5_6  flow_out_0_11_5  1
    zhead_0_11_5_6  flow_in_0_11_6  1
    zhead_0_11_5_6  flow_cost_0_11  -0.5235987755982987
    zhead_0_11_5_7  flow_out_0_11_5  1
    zhead_0_11_5_7  flow_in_0_11_7  1
    zhead_0_11_5_7  flow_cost_0_11  -1.0471975511965974
    zhead_0_11_6_4  flow_out_0_11_6  1
    zhead_0_11_6_4  flow_in_0_11_4  1
    zhead_0_11_6_4  flow_cost_0_11  -1.0471975511965983
    zhead_0_11_6_5  flow_out_0_11_6  1
    zhead_0_11_6_5  flow_in_0_11_5  1
    zhead_0_11_6_5  flow_cost_0_11  -0.5235987755982983
    zhead_0_11_6_6  flow_out_0_11_6  1
    zhead_0_11_6_6  flow_in_0_11_6  1
    zhead_0_11_6_7  flow_out_0_11_6  1
    zhead_0_11_6_7  flow_in_0_11_7  1
    zhead_0_11_6_7  flow_cost_0_11  -0.5235987755982987
    zhead_0_11_6_8  flow_out_0_11_6  1
    zhead_0_11_6_8  flow_in_0_11_8  1
    zhead_0_11_6_8  flow_cost_0_11  -1.0471975511965974
    zhead_0_11_7_5  flow_out_0_11_7  1
    zhead_0_11_7_5  flow_in_0_11_5  1
    zhead_0_11_7_5  flow_cost_0_11  -1.0471975511965974
    zhead_0_11_7_6  flow_out_0_11_7  1
    zhead_0_11_7_6  flow_in_0_11_6  1
    zhead_0_11_7_6  flow_cost_0_11  -0.5235987755982983
    zhead_0_11_7_7  flow_out_0_11_7  1
    zhead_0_11_7_7  flow_in_0_11_7  1
    zhead_0_11_7_8  flow_out_0_11_7  1
    zhead_0_11_7_8  flow_in_0_11_8  1
    zhead_0_11_7_8  flow_cost_0_11  -0.5235987755982987
    zhead_0_11_7_9  flow_out_0_11_7  1
    zhead_0_11_7_9  flow_in_0_11_9  1
    zhead_0_11_7_9  flow_cost_0_11  -1.0471975511965979
    zhead_0_11_8_6  flow_out_0_11_8  1
    zhead_0_11_8_6  flow_in_0_11_6  1
    zhead_0_11_8_6  flow_cost_0_11  -1.0471975511965974
    zhead_0_11_8_7  flow_out_0_11_8  1
    zhead_0_11_8_7  flow_in_0_11_7  1
    zhead_0_11_8_7  flow_cost_0_11  -0.5235987755982983
    zhead_0_11_8_8  flow_out_0_11_8  1
    zhead_0_11_8_8  flow_in_0_11_8  1
    zhead_0_11_8_9  flow_out_0_11_8  1
    zhead_0_11_8_9  flow_in_0_11_9  1
    zhead_0_11_8_9  flow_cost_0_11  -0.5235987755982991
    zhead_0_11_8_10  flow_out_0_11_8  1
    zhead_0_11_8_10  flow_in_0_11_10  1
    zhead_0_11_8_10  flow_cost_0_11  -1.0471975511965983
    zhead_0_11_9_7  flow_out_0_11_9  1
    zhead_0_11_9_7  flow_in_0_11_7  1
    zhead_0_11_9_7  flow_cost_0_11  -1.0471975511965983
    zhead_0_11_9_8  flow_out_0_11_9  1
    zhead_0_11_9_8  flow_in_0_11_8  1
    zhead_0_11_9_8  flow_cost_0_11  -0.5235987755982991
    zhead_0_11_9_9  flow_out_0_11_9  1
    zhead_0_11_9_9  flow_in_0_11_9  1
    zhead_0_11_9_10  flow_out_0_11_9  1
    zhead_0_11_9_10  flow_in_0_11_10  1
    zhead_0_11_9_10  flow_cost_0_11  -0.5235987755982991
    zhead_0_11_9_11  flow_out_0_11_9  1
    zhead_0_11_9_11  flow_in_0_11_11  1
    zhead_0_11_9_11  flow_cost_0_11  -1.0471975511965974
    zhead_0_11_10_0  flow_out_0_11_10  1
    zhead_0_11_10_0  flow_in_0_11_0  1
    zhead_0_11_10_0  flow_cost_0_11  -1.0471975511965974
    zhead_0_11_10_8  flow_out_0_11_10  1
    zhead_0_11_10_8  flow_in_0_11_8  1
    zhead_0_11_10_8  flow_cost_0_11  -1.0471975511965983
    zhead_0_11_10_9  flow_out_0_11_10  1
    zhead_0_11_10_9  flow_in_0_11_9  1
    zhead_0_11_10_9  flow_cost_0_11  -0.5235987755982991
    zhead_0_11_10_10  flow_out_0_11_10  1
    zhead_0_11_10_10  flow_in_0_11_10  1
    zhead_0_11_10_11  flow_out_0_11_10  1
    zhead_0_11_10_11  flow_in_0_11_11  1
    zhead_0_11_10_11  flow_cost_0_11  -0.5235987755982983
    zhead_0_11_11_0  flow_out_0_11_11  1
    zhead_0_11_11_0  flow_in_0_11_0  1
    zhead_0_11_11_0  flow_cost_0_11  -0.5235987755982991
    zhead_0_11_11_1  flow_out_0_11_11  1
    zhead_0_11_11_1  flow_in_0_11_1  1
    zhead_0_11_11_1  flow_cost_0_11  -1.0471975511965983
    zhead_0_11_11_9  flow_out_0_11_11  1
    zhead_0_11_11_9  flow_in_0_11_9  1
    zhead_0_11_11_9  flow_cost_0_11  -1.0471975511965974
    zhead_0_11_11_10  flow_out_0_11_11  1
    zhead_0_11_11_10  flow_in_0_11_10  1
    zhead_0_11_11_10  flow_cost_0_11  -0.5235987755982983
    zhead_0_11_11_11  flow_out_0_11_11  1
    zhead_0_11_11_11  flow_in_0_11_11  1
    dpsiabs_0_11  obj       0.1
    dpsiabs_0_11  flow_cost_0_11  1
    zhead_1_0_7_5  flow_out_1_0_7  1
    zhead_1_0_7_5  flow_in_1_0_5  1
    zhead_1_0_7_5  flow_cost_1_0  -1.0471975511965974
    zhead_1_0_7_6  flow_out_1_0_7  1
    zhead_1_0_7_6  flow_in_1_0_6  1
    zhead_1_0_7_6  flow_cost_1_0  -0.5235987755982983
    zhead_1_0_7_7  flow_out_1_0_7  1
    zhead_1_0_7_7  flow_in_1_0_7  1
    zhead_1_0_7_8  flow_out_1_0_7  1
    zhead_1_0_7_8  flow_in_1_0_8  1
    zhead_1_0_7_8  flow_cost_1_0  -0.5235987755982987
    zhead_1_0_7_9  flow_out_1_0_7  1
    zhead_1_0_7_9  flow_in_1_0_9  1
    zhead_1_0_7_9  flow_cost_1_0  -1.0471975511965979
    dpsiabs_1_0  obj       0.1
    dpsiabs_1_0  flow_cost_1_0  1
    zhead_1_1_0_0  flow_out_1_1_0  1
    zhead_1_1_0_0  flow_in_1_1_0  1
    zhead_1_1_0_1  flow_out_1_1_0  1
    zhead_1_1_0_1  flow_in_1_1_1  1
    zhead_1_1_0_1  flow_cost_1_1  -0.5235987755982988
    zhead_1_1_0_2  flow_out_1_1_0  1
    zhead_1_1_0_2  flow_in_1_1_2  1
    zhead_1_1_0_2  flow_cost_1_1  -1.0471975511965976
    zhead_1_1_0_10  flow_out_1_1_0  1
    zhead_1_1_0_10  flow_in_1_1_10  1
    zhead_1_1_0_10  flow_cost_1_1  -1.0471975511965974
    zhead_1_1_0_11  flow_out_1_1_0  1
    zhead_1_1_0_11  flow_in_1_1_11  1
    zhead_1_1_0_11  flow_cost_1_1  -0.5235987755982991
    zhead_1_1_1_0  flow_out_1_1_1  1
    zhead_1_1_1_0  flow_in_1_1_0  1
    zhead_1_1_1_0  flow_cost_1_1  -0.5235987755982991
    zhead_1_1_1_1  flow_out_1_1_1  1
    zhead_1_1_1_1  flow_in_1_1_1  1
    zhead_1_1_1_2  flow_out_1_1_1  1
    zhead_1_1_1_2  flow_in_1_1_2  1
    zhead_1_1_1_2  flow_cost_1_1  -0.5235987755982988
    zhead_1_1_1_3  flow_out_1_1_1  1
    zhead_1_1_1_3  flow_in_1_1_3  1
    zhead_1_1_1_3  flow_cost_1_1  -1.0471975511965979
    zhead_1_1_1_11  flow_out_1_1_1  1
    zhead_1_1_1_11  flow_in_1_1_11  1
    zhead_1_1_1_11  flow_cost_1_1  -1.0471975511965983
    zhead_1_1_2_0  flow_out_1_1_2  1
    zhead_1_1_2_0  flow_in_1_1_0  1
    zhead_1_1_2_0  flow_cost_1_1  -1.0471975511965974
    zhead_1_1_2_1  flow_out_1_1_2  1
    zhead_1_1_2_1  flow_in_1_1_1  1
    zhead_1_1_2_1  flow_cost_1_1  -0.5235987755982991
    zhead_1_1_2_2  flow_out_1_1_2  1
    zhead_1_1_2_2  flow_in_1_1_2  1
    zhead_1_1_2_3  flow_out_1_1_2  1
    zhead_1_1_2_3  flow_in_1_1_3  1
    zhead_1_1_2_3  flow_cost_1_1  -0.5235987755982989
    zhead_1_1_2_4  flow_out_1_1_2  1
    zhead_1_1_2_4  flow_in_1_1_4  1
    zhead_1_1_2_4  flow_cost_1_1  -1.0471975511965976
    zhead_1_1_3_1  flow_out_1_1_3  1
    zhead_1_1_3_1  flow_in_1_1_1  1
    zhead_1_1_3_1  flow_cost_1_1  -1.0471975511965983
    zhead_1_1_3_2  flow_out_1_1_3  1
    zhead_1_1_3_2  flow_in_1_1_2  1
    zhead_1_1_3_2  flow_cost_1_1  -0.5235987755982991
    zhead_1_1_3_3  flow_out_1_1_3  1
    zhead_1_1_3_3  flow_in_1_1_3  1
    zhead_1_1_3_4  flow_out_1_1_3  1
    zhead_1_1_3_4  flow_in_1_1_4  1
    zhead_1_1_3_4  flow_cost_1_1  -0.5235987755982987
    zhead_1_1_3_5  flow_out_1_1_3  1
    zhead_1_1_3_5  flow_in_1_1_5  1
    zhead_1_1_3_5  flow_cost_1_1  -1.0471975511965979
    zhead_1_1_4_2  flow_out_1_1_4  1
    zhead_1_1_4_2  flow_in_1_1_2  1
    zhead_1_1_4_2  flow_cost_1_1  -1.0471975511965974
    zhead_1_1_4_3  flow_out_1_1_4  1
    zhead_1_1_4_3  flow_in_1_1_3  1
    zhead_1_1_4_3  flow_cost_1_1  -0.5235987755982983
    zhead_1_1_4_4  flow_out_1_1_4  1
    zhead_1_1_4_4  flow_in_1_1_4  1
    zhead_1_1_4_5  flow_out_1_1_4  1
    zhead_1_1_4_5  flow_in_1_1_5  1
    zhead_1_1_4_5  flow_cost_1_1  -0.5235987755982991
    zhead_1_1_4_6  flow_out_1_1_4  1
    zhead_1_1_4_6  flow_in_1_1_6  1
    zhead_1_1_4_6  flow_cost_1_1  -1.0471975511965979
    zhead_1_1_5_3  flow_out_1_1_5  1
    zhead_1_1_5_3  flow_in_1_1_3  1
    zhead_1_1_5_3  flow_cost_1_1  -1.0471975511965983
    zhead_1_1_5_4  flow_out_1_1_5  1
    zhead_1_1_5_4  flow_in_1_1_4  1
    zhead_1_1_5_4  flow_cost_1_1  -0.5235987755982991
    zhead_1_1_5_5  flow_out_1_1_5  1
    zhead_1_1_5_5  flow_in_1_1_5  1
    zhead_1_1_5_6  flow_out_1_1_5  1
    zhead_1_1_5_6  flow_in_1_1_6  1
    zhead_1_1_5_6  flow_cost_1_1  -0.5235987755982987
    zhead_1_1_5_7  flow_out_1_1_5  1
    zhead_1_1_5_7  flow_in_1_1_7  1
    zhead_1_1_5_7  flow_cost_1_1  -1.0471975511965974
    zhead_1_1_6_4  flow_out_1_1_6  1
    zhead_1_1_6_4  flow_in_1_1_4  1
    zhead_1_1_6_4  flow_cost_1_1  -1.0471975511965983
    zhead_1_1_6_5  flow_out_1_1_6  1
    zhead_1_1_6_5  flow_in_1_1_5  1
    zhead_1_1_6_5  flow_cost_1_1  -0.5235987755982983
    zhead_1_1_6_6  flow_out_1_1_6  1
    zhead_1_1_6_6  flow_in_1_1_6  1
    zhead_1_1_6_7  flow_out_1_1_6  1
    zhead_1_1_6_7  flow_in_1_1_7  1
    zhead_1_1_6_7  flow_cost_1_1  -0.5235987755982987
    zhead_1_1_6_8  flow_out_1_1_6  1
    zhead_1_1_6_8  flow_in_1_1_8  1
    zhead_1_1_6_8  flow_cost_1_1  -1.0471975511965974
    zhead_1_1_7_5  flow_out_1_1_7  1
    zhead_1_1_7_5  flow_in_1_1_5  1
    zhead_1_1_7_5  flow_cost_1_1  -1.0471975511965974
    zhead_1_1_7_6  flow_out_1_1_7  1
    zhead_1_1_7_6  flow_in_1_1_6  1
    zhead_1_1_7_6  flow_cost_1_1  -0.5235987755982983
    zhead_1_1_7_7  flow_out_1_1_7  1
    zhead_1_1_7_7  flow_in_1_1_7  1
    zhead_1_1_7_8  flow_out_1_1_7  1
    zhead_1_1_7_8  flow_in_1_1_8  1
    zhead_1_1_7_8  flow_cost_1_1  -0.5235987755982987
    zhead_1_1_7_9  flow_out_1_1_7  1
    zhead_1_1_7_9  flow_in_1_1_9  1
    zhead_1_1_7_9  flow_cost_1_1  -1.0471975511965979
    zhead_1_1_8_6  flow_out_1_1_8  1
    zhead_1_1_8_6  flow_in_1_1_6  1
    zhead_1_1_8_6  flow_cost_1_1  -1.0471975511965974
    zhead_1_1_8_7  flow_out_1_1_8  1
    zhead_1_1_8_7  flow_in_1_1_7  1
    zhead_1_1_8_7  flow_cost_1_1  -0.5235987755982983
    zhead_1_1_8_8  flow_out_1_1_8  1
    zhead_1_1_8_8  flow_in_1_1_8  1
    zhead_1_1_8_9  flow_out_1_1_8  1
    zhead_1_1_8_9  flow_in_1_1_9  1
    zhead_1_1_8_9  flow_cost_1_1  -0.5235987755982991
    zhead_1_1_8_10  flow_out_1_1_8  1
    zhead_1_1_8_10  flow_in_1_1_10  1
    zhead_1_1_8_10  flow_cost_1_1  -1.0471975511965983
    zhead_1_1_9_7  flow_out_1_1_9  1
    zhead_1_1_9_7  flow_in_1_1_7  1
    zhead_1_1_9_7  flow_cost_1_1  -1.0471975511965983
    zhead_1_1_9_8  flow_out_1_1_9  1
    zhead_1_1_9_8  flow_in_1_1_8  1
    zhead_1_1_9_8  flow_cost_1_1  -0.5235987755982991
    zhead_1_1_9_9  flow_out_1_1_9  1
    zhead_1_1_9_9  flow_in_1_1_9  1
    zhead_1_1_9_10  flow_out_1_1_9  1
    zhead_1_1_9_10  flow_in_1_1_10  1
    zhead_1_1_9_10  flow_cost_1_1  -0.5235987755982991
    zhead_1_1_9_11  flow_out_1_1_9  1
    zhead_1_1_9_11  flow_in_1_1_11  1
    zhead_1_1_9_11  flow_cost_1_1  -1.0471975511965974
    zhead_1_1_10_0  flow_out_1_1_10  1
    zhead_1_1_10_0  flow_in_1_1_0  1
    zhead_1_1_10_0  flow_cost_1_1  -1.0471975511965974
    zhead_1_1_10_8  flow_out_1_1_10  1
    zhead_1_1_10_8  flow_in_1_1_8  1
    zhead_1_1_10_8  flow_cost_1_1  -1.0471975511965983
    zhead_1_1_10_9  flow_out_1_1_10  1
    zhead_1_1_10_9  flow_in_1_1_9  1
    zhead_1_1_10_9  flow_cost_1_1  -0.5235987755982991
    zhead_1_1_10_10  flow_out_1_1_10  1
    zhead_1_1_10_10  flow_in_1_1_10  1
    zhead_1_1_10_11  flow_out_1_1_10  1
    zhead_1_1_10_11  flow_in_1_1_11  1
    zhead_1_1_10_11  flow_cost_1_1  -0.5235987755982983
    zhead_1_1_11_0  flow_out_1_1_11  1
    zhead_1_1_11_0  flow_in_1_1_0  1
    zhead_1_1_11_0  flow_cost_1_1  -0.5235987755982991
    zhead_1_1_11_1  flow_out_1_1_11  1
    zhead_1_1_11_1  flow_in_1_1_1  1
    zhead_1_1_11_1  flow_cost_1_1  -1.0471975511965983
    zhead_1_1_11_9  flow_out_1_1_11  1
    zhead_1_1_11_9  flow_in_1_1_9  1
    zhead_1_1_11_9  flow_cost_1_1  -1.0471975511965974
    zhead_1_1_11_10  flow_out_1_1_11  1
    zhead_1_1_11_10  flow_in_1_1_10  1
    zhead_1_1_11_10  flow_cost_1_1  -0.5235987755982983
    zhead_1_1_11_11  flow_out_1_1_11  1
    zhead_1_1_11_11  flow_in_1_1_11  1
    dpsiabs_1_1  obj       0.1
    dpsiabs_1_1  flow_cost_1_1  1
    zhead_1_2_0_0  flow_out_1_2_0  1
    zhead_1_2_0_0  flow_in_1_2_0  1
    zhead_1_2_0_1  flow_out_1_2_0  1
    zhead_1_2_0_1  flow_in_1_2_1  1
    zhead_1_2_0_1  flow_cost_1_2  -0.5235987755982988
    zhead_1_2_0_2  flow_out_1_2_0  1
    zhead_1_2_0_2  flow_in_1_2_2  1
    zhead_1_2_0_2  flow_cost_1_2  -1.0471975511965976
    zhead_1_2_0_10  flow_out_1_2_0  1
    zhead_1_2_0_10  flow_in_1_2_10  1
    zhead_1_2_0_10  flow_cost_1_2  -1.0471975511965974
    zhead_1_2_0_11  flow_out_1_2_0  1
    zhead_1_2_0_11  flow_in_1_2_11  1
    zhead_1_2_0_11  flow_cost_1_2  -0.5235987755982991
    zhead_1_2_1_0  flow_out_1_2_1  1
    zhead_1_2_1_0  flow_in_1_2_0  1
    zhead_1_2_1_0  flow_cost_1_2  -0.5235987755982991
    zhead_1_2_1_1  flow_out_1_2_1  1
    zhead_1_2_1_1  flow_in_1_2_1  1
    zhead_1_2_1_2  flow_out_1_2_1  1
    zhead_1_2_1_2  flow_in_1_2_2  1
    zhead_1_2_1_2  flow_cost_1_2  -0.5235987755982988
    zhead_1_2_1_3  flow_out_1_2_1  1
    zhead_1_2_1_3  flow_in_1_2_3  1
    zhead_1_2_1_3  flow_cost_1_2  -1.0471975511965979
    zhead_1_2_1_11  flow_out_1_2_1  1
    zhead_1_2_1_11  flow_in_1_2_11  1
    zhead_1_2_1_11  flow_cost_1_2  -1.0471975511965983
    zhead_1_2_2_0  flow_out_1_2_2  1
    zhead_1_2_2_0  flow_in_1_2_0  1
    zhead_1_2_2_0  flow_cost_1_2  -1.0471975511965974
    zhead_1_2_2_1  flow_out_1_2_2  1
    zhead_1_2_2_1  flow_in_1_2_1  1
    zhead_1_2_2_1  flow_cost_1_2  -0.5235987755982991
    zhead_1_2_2_2  flow_out_1_2_2  1
    zhead_1_2_2_2  flow_in_1_2_2  1
    zhead_1_2_2_3  flow_out_1_2_2  1
    zhead_1_2_2_3  flow_in_1_2_3  1
    zhead_1_2_2_3  flow_cost_1_2  -0.5235987755982989
    zhead_1_2_2_4  flow_out_1_2_2  1
    zhead_1_2_2_4  flow_in_1_2_4  1
    zhead_1_2_2_4  flow_cost_1_2  -1.0471975511965976
    zhead_1_2_3_1  flow_out_1_2_3  1
    zhead_1_2_3_1  flow_in_1_2_1  1
    zhead_1_2_3_1  flow_cost_1_2  -1.0471975511965983
    zhead_1_2_3_2  flow_out_1_2_3  1
    zhead_1_2_3_2  flow_in_1_2_2  1
    zhead_1_2_3_2  flow_cost_1_2  -0.5235987755982991
    zhead_1_2_3_3  flow_out_1_2_3  1
    zhead_1_2_3_3  flow_in_1_2_3  1
    zhead_1_2_3_4  flow_out_1_2_3  1
    zhead_1_2_3_4  flow_in_1_2_4  1
    zhead_1_2_3_4  flow_cost_1_2  -0.5235987755982987
    zhead_1_2_3_5  flow_out_1_2_3  1
    zhead_1_2_3_5  flow_in_1_2_5  1
    zhead_1_2_3_5  flow_cost_1_2  -1.0471975511965979
    zhead_1_2_4_2  flow_out_1_2_4  1
    zhead_1_2_4_2  flow_in_1_2_2  1
    zhead_1_2_4_2  flow_cost_1_2  -1.0471975511965974
    zhead_1_2_4_3  flow_out_1_2_4  1
    zhead_1_2_4_3  flow_in_1_2_3  1
    zhead_1_2_4_3  flow_cost_1_2  -0.5235987755982983
    zhead_1_2_4_4  flow_out_1_2_4  1
    zhead_1_2_4_4  flow_in_1_2_4  1
    zhead_1_2_4_5  flow_out_1_2_4  1
    zhead_1_2_4_5  flow_in_1_2_5  1
    zhead_1_2_4_5  flow_cost_1_2  -0.5235987755982991
    zhead_1_2_4_6  flow_out_1_2_4  1
    zhead_1_2_4_6  flow_in_1_2_6  1
    zhead_1_2_4_6  flow_cost_1_2  -1.0471975511965979
    zhead_1_2_5_3  flow_out_1_2_5  1
    zhead_1_2_5_3  flow_in_1_2_3  1
    zhead_1_2_5_3  flow_cost_1_2  -1.0471975511965983
    zhead_1_2_5_4  flow_out_1_2_5  1
    zhead_1_2_5_4  flow_in_1_2_4  1
    zhead_1_2_5_4  flow_cost_1_2  -0.5235987755982991
    zhead_1_2_5_5  flow_out_1_2_5  1
    zhead_1_2_5_5  flow_in_1_2_5  1
    zhead_1_2_5_6  flow_out_1_2_5  1
    zhead_1_2_5_6  flow_in_1_2_6  1
    zhead_1_2_5_6  flow_cost_1_2  -0.5235987755982987
    zhead_1_2_5_7  flow_out_1_2_5  1
    zhead_1_2_5_7  flow_in_1_2_7  1
    zhead_1_2_5_7  flow_cost_1_2  -1.0471975511965974
    zhead_1_2_6_4  flow_out_1_2_6  1
    zhead_1_2_6_4  flow_in_1_2_4  1
    zhead_1_2_6_4  flow_cost_1_2  -1.0471975511965983
    zhead_1_2_6_5  flow_out_1_2_6  1
    zhead_1_2_6_5  flow_in_1_2_5  1
    zhead_1_2_6_5  flow_cost_1_2  -0.5235987755982983
    zhead_1_2_6_6  flow_out_1_2_6  1
    zhead_1_2_6_6  flow_in_1_2_6  1
    zhead_1_2_6_7  flow_out_1_2_6  1
    zhead_1_2_6_7  flow_in_1_2_7  1
    zhead_1_2_6_7  flow_cost_1_2  -0.5235987755982987
    zhead_1_2_6_8  flow_out_1_2_6  1
    zhead_1_2_6_8  flow_in_1_2_8  1
    zhead_1_2_6_8  flow_cost_1_2  -1.0471975511965974
    zhead_1_2_7_5  flow_out_1_2_7  1
    zhead_1_2_7_5  flow_in_1_2_5  1
    zhead_1_2_7_5  flow_cost_1_2  -1.0471975511965974
    zhead_1_2_7_6  flow_out_1_2_7  1
    zhead_1_2_7_6  flow_in_1_2_6  1
    zhead_1_2_7_6  flow_cost_1_2  -0.5235987755982983
    zhead_1_2_7_7  flow_out_1_2_7  1
    zhead_1_2_7_7  flow_in_1_2_7  1
    zhead_1_2_7_8  flow_out_1_2_7  1
    zhead_1_2_7_8  flow_in_1_2_8  1
    zhead_1_2_7_8  flow_cost_1_2  -0.5235987755982987
    zhead_1_2_7_9  flow_out_1_2_7  1
    zhead_1_2_7_9  flow_in_1_2_9  1
    zhead_1_2_7_9  flow_cost_1_2  -1.0471975511965979
    zhead_1_2_8_6  flow_out_1_2_8  1
    zhead_1_2_8_6  flow_in_1_2_6  1
    zhead_1_2_8_6  flow_cost_1_2  -1.0471975511965974
    zhead_1_2_8_7  flow_out_1_2_8  1
    zhead_1_2_8_7  flow_in_1_2_7  1
    zhead_1_2_8_7  flow_cost_1_2  -0.5235987755982983
    zhead_1_2_8_8  flow_out_1_2_8  1
    zhead_1_2_8_8  flow_in_1_2_8  1
    zhead_1_2_8_9  flow_out_1_2_8  1
    zhead_1_2_8_9  flow_in_1_2_9  1
    zhead_1_2_8_9  flow_cost_1_2  -0.5235987755982991
    zhead_1_2_8_10  flow_out_1_2_8  1
    zhead_1_2_8_10  flow_in_1_2_10  1
    zhead_1_2_8_10  flow_cost_1_2  -1.0471975511965983
    zhead_1_2_9_7  flow_out_1_2_9  1
    zhead_1_2_9_7  flow_in_1_2_7  1
    zhead_1_2_9_7  flow_cost_1_2  -1.0471975511965983
    zhead_1_2_9_8  flow_out_1_2_9  1
    zhead_1_2_9_8  flow_in_1_2_8  1
    zhead_1_2_9_8  flow_cost_1_2  -0.5235987755982991
    zhead_1_2_9_9  flow_out_1_2_9  1
    zhead_1_2_9_9  flow_in_1_2_9  1
    zhead_1_2_9_10  flow_out_1_2_9  1
    zhead_1_2_9_10  flow_in_1_2_10  1
    zhead_1_2_9_10  flow_cost_1_2  -0.5235987755982991
    zhead_1_2_9_11  flow_out_1_2_9  1
    zhead_1_2_9_11  flow_in_1_2_11  1
    zhead_1_2_9_11  flow_cost_1_2  -1.0471975511965974
    zhead_1_2_10_0  flow_out_1_2_10  1
    zhead_1_2_10_0  flow_in_1_2_0  1
    zhead_1_2_10_0  flow_cost_1_2  -1.0471975511965974
    zhead_1_2_10_8  flow_out_1_2_10  1
    zhead_1_2_10_8  flow_in_1_2_8  1
    zhead_1_2_10_8  flow_cost_1_2  -1.0471975511965983
    zhead_1_2_10_9  flow_out_1_2_10  1
    zhead_1_2_10_9  flow_in_1_2_9  1
    zhead_1_2_10_9  flow_cost_1_2  -0.5235987755982991
    zhead_1_2_10_10  flow_out_1_2_10  1
    zhead_1_2_10_10  flow_in_1_2_10  1
    zhead_1_2_10_11  flow_out_1_2_10  1
    zhead_1_2_10_11  flow_in_1_2_11  1
    zhead_1_2_10_11  flow_cost_1_2  -0.5235987755982983
    zhead_1_2_11_0  flow_out_1_2_11  1
    zhead_1_2_11_0  flow_in_1_2_0  1
    zhead_1_2_11_0  flow_cost_1_2  -0.5235987755982991
    zhead_1_2_11_1  flow_out_1_2_11  1
    zhead_1_2_11_1  flow_in_1_2_1  1
    zhead_1_2_11_1  flow_cost_1_2  -1.0471975511965983
    zhead_1_2_11_9  flow_out_1_2_11  1
    zhead_1_2_11_9  flow_in_1_2_9  1
    zhead_1_2_11_9  flow_cost_1_2  -1.0471975511965974
    zhead_1_2_11_10  flow_out_1_2_11  1
    zhead_1_2_11_10  flow_in_1_2_10  1
    zhead_1_2_11_10  flow_cost_1_2  -0.5235987755982983
    zhead_1_2_11_11  flow_out_1_2_11  1
    zhead_1_2_11_11  flow_in_1_2_11  1
    dpsiabs_1_2  obj       0.1
    dpsiabs_1_2  flow_cost_1_2  1
    zhead_1_3_0_0  flow_out_1_3_0  1
    zhead_1_3_0_0  flow_in_1_3_0  1
    zhead_1_3_0_1  flow_out_1_3_0  1
    zhead_1_3_0_1  flow_in_1_3_1  1
    zhead_1_3_0_1  flow_cost_1_3  -0.5235987755982988
    zhead_1_3_0_2  flow_out_1_3_0  1
    zhead_1_3_0_2  flow_in_1_3_2  1
    zhead_1_3_0_2  flow_cost_1_3  -1.0471975511965976
    zhead_1_3_0_10  flow_out_1_3_0  1
    zhead_1_3_0_10  flow_in_1_3_10  1
    zhead_1_3_0_10  flow_cost_1_3  -1.0471975511965974
    zhead_1_3_0_11  flow_out_1_3_0  1
    zhead_1_3_0_11  flow_in_1_3_11  1
    zhead_1_3_0_11  flow_cost_1_3  -0.5235987755982991
    zhead_1_3_1_0  flow_out_1_3_1  1
    zhead_1_3_1_0  flow_in_1_3_0  1
    zhead_1_3_1_0  flow_cost_1_3  -0.5235987755982991
    zhead_1_3_1_1  flow_out_1_3_1  1
    zhead_1_3_1_1  flow_in_1_3_1  1
    zhead_1_3_1_2  flow_out_1_3_1  1
    zhead_1_3_1_2  flow_in_1_3_2  1
    zhead_1_3_1_2  flow_cost_1_3  -0.5235987755982988
    zhead_1_3_1_3  flow_out_1_3_1  1
    zhead_1_3_1_3  flow_in_1_3_3  1
    zhead_1_3_1_3  flow_cost_1_3  -1.0471975511965979
    zhead_1_3_1_11  flow_out_1_3_1  1
    zhead_1_3_1_11  flow_in_1_3_11  1
    zhead_1_3_1_11  flow_cost_1_3  -1.0471975511965983
    zhead_1_3_2_0  flow_out_1_3_2  1
    zhead_1_3_2_0  flow_in_1_3_0  1
    zhead_1_3_2_0  flow_cost_1_3  -1.0471975511965974
    zhead_1_3_2_1  flow_out_1_3_2  1
    zhead_1_3_2_1  flow_in_1_3_1  1
    zhead_1_3_2_1  flow_cost_1_3  -0.5235987755982991
    zhead_1_3_2_2  flow_out_1_3_2  1
    zhead_1_3_2_2  flow_in_1_3_2  1
    zhead_1_3_2_3  flow_out_1_3_2  1
    zhead_1_3_2_3  flow_in_1_3_3  1
    zhead_1_3_2_3  flow_cost_1_3  -0.5235987755982989
    zhead_1_3_2_4  flow_out_1_3_2  1
    zhead_1_3_2_4  flow_in_1_3_4  1
    zhead_1_3_2_4  flow_cost_1_3  -1.0471975511965976
    zhead_1_3_3_1  flow_out_1_3_3  1
    zhead_1_3_3_1  flow_in_1_3_1  1
    zhead_1_3_3_1  flow_cost_1_3  -1.0471975511965983
    zhead_1_3_3_2  flow_out_1_3_3  1
    zhead_1_3_3_2  flow_in_1_3_2  1
    zhead_1_3_3_2  flow_cost_1_3  -0.5235987755982991
    zhead_1_3_3_3  flow_out_1_3_3  1
    zhead_1_3_3_3  flow_in_1_3_3  1
    zhead_1_3_3_4  flow_out_1_3_3  1
    zhead_1_3_3_4  flow_in_1_3_4  1
    zhead_1_3_3_4  flow_cost_1_3  -0.5235987755982987
    zhead_1_3_3_5  flow_out_1_3_3  1
    zhead_1_3_3_5  flow_in_1_3_5  1
    zhead_1_3_3_5  flow_cost_1_3  -1.0471975511965979
    zhead_1_3_4_2  flow_out_1_3_4  1
    zhead_1_3_4_2  flow_in_1_3_2  1
    zhead_1_3_4_2  flow_cost_1_3  -1.0471975511965974
    zhead_1_3_4_3  flow_out_1_3_4  1
    zhead_1_3_4_3  flow_in_1_3_3  1
    zhead_1_3_4_3  flow_cost_1_3  -0.5235987755982983
    zhead_1_3_4_4  flow_out_1_3_4  1
    zhead_1_3_4_4  flow_in_1_3_4  1
    zhead_1_3_4_5  flow_out_1_3_4  1
    zhead_1_3_4_5  flow_in_1_3_5  1
    zhead_1_3_4_5  flow_cost_1_3  -0.5235987755982991
    zhead_1_3_4_6  flow_out_1_3_4  1
    zhead_1_3_4_6  flow_in_1_3_6  1
    zhead_1_3_4_6  flow_cost_1_3  -1.0471975511965979
    zhead_1_3_5_3  flow_out_1_3_5  1
    zhead_1_3_5_3  flow_in_1_3_3  1
    zhead_1_3_5_3  flow_cost_1_3  -1.0471975511965983
    zhead_1_3_5_4  flow_out_1_3_5  1
    zhead_1_3_5_4  flow_in_1_3_4  1
    zhead_1_3_5_4  flow_cost_1_3  -0.5235987755982991
    zhead_1_3_5_5  flow_out_1_3_5  1
    zhead_1_3_5_5  flow_in_1_3_5  1
    zhead_1_3_5_6  flow_out_1_3_5  1
    zhead_1_3_5_6  flow_in_1_3_6  1
    zhead_1_3_5_6  flow_cost_1_3  -0.5235987755982987
    zhead_1_3_5_7  flow_out_1_3_5  1
    zhead_1_3_5_7  flow_in_1_3_7  1
    zhead_1_3_5_7  flow_cost_1_3  -1.0471975511965974
    zhead_1_3_6_4  flow_out_1_3_6  1
    zhead_1_3_6_4  flow_in_1_3_4  1
    zhead_1_3_6_4  flow_cost_1_3  -1.0471975511965983
    zhead_1_3_6_5  flow_out_1_3_6  1
    zhead_1_3_6_5  flow_in_1_3_5  1
    zhead_1_3_6_5  flow_cost_1_3  -0.5235987755982983
    zhead_1_3_6_6  flow_out_1_3_6  1
    zhead_1_3_6_6  flow_in_1_3_6  1
    zhead_1_3_6_7  flow_out_1_3_6  1
    zhead_1_3_6_7  flow_in_1_3_7  1
    zhead_1_3_6_7  flow_cost_1_3  -0.5235987755982987
    zhead_1_3_6_8  flow_out_1_3_6  1
    zhead_1_3_6_8  flow_in_1_3_8  1
    zhead_1_3_6_8  flow_cost_1_3  -1.0471975511965974
    zhead_1_3_7_5  flow_out_1_3_7  1
    zhead_1_3_7_5  flow_in_1_3_5  1
    zhead_1_3_7_5  flow_cost_1_3  -1.0471975511965974
    zhead_1_3_7_6  flow_out_1_3_7  1
    zhead_1_3_7_6  flow_in_1_3_6  1
    zhead_1_3_7_6  flow_cost_1_3  -0.5235987755982983
    zhead_1_3_7_7  flow_out_1_3_7  1
    zhead_1_3_7_7  flow_in_1_3_7  1
    zhead_1_3_7_8  flow_out_1_3_7  1
    zhead_1_3_7_8  flow_in_1_3_8  1
    zhead_1_3_7_8  flow_cost_1_3  -0.5235987755982987
    zhead_1_3_7_9  flow_out_1_3_7  1
    zhead_1_3_7_9  flow_in_1_3_9  1
    zhead_1_3_7_9  flow_cost_1_3  -1.0471975511965979
    zhead_1_3_8_6  flow_out_1_3_8  1
    zhead_1_3_8_6  flow_in_1_3_6  1
    zhead_1_3_8_6  flow_cost_1_3  -1.0471975511965974
    zhead_1_3_8_7  flow_out_1_3_8  1
    zhead_1_3_8_7  flow_in_1_3_7  1
    zhead_1_3_8_7  flow_cost_1_3  -0.5235987755982983
    zhead_1_3_8_8  flow_out_1_3_8  1
    zhead_1_3_8_8  flow_in_1_3_8  1
    zhead_1_3_8_9  flow_out_1_3_8  1
    zhead_1_3_8_9  flow_in_1_3_9  1
    zhead_1_3_8_9  flow_cost_1_3  -0.5235987755982991
    zhead_1_3_8_10  flow_out_1_3_8  1
    zhead_1_3_8_10  flow_in_1_3_10  1
    zhead_1_3_8_10  flow_cost_1_3  -1.0471975511965983
    zhead_1_3_9_7  flow_out_1_3_9  1
    zhead_1_3_9_7  flow_in_1_3_7  1
    zhead_1_3_9_7  flow_cost_1_3  -1.0471975511965983
    zhead_1_3_9_8  flow_out_1_3_9  1
    zhead_1_3_9_8  flow_in_1_3_8  1
    zhead_1_3_9_8  flow_cost_1_3  -0.5235987755982991
    zhead_1_3_9_9  flow_out_1_3_9  1
    zhead_1_3_9_9  flow_in_1_3_9  1
    zhead_1_3_9_10  flow_out_1_3_9  1
    zhead_1_3_9_10  flow_in_1_3_10  1
    zhead_1_3_9_10  flow_cost_1_3  -0.5235987755982991
    zhead_1_3_9_11  flow_out_1_3_9  1
    zhead_1_3_9_11  flow_in_1_3_11  1
    zhead_1_3_9_11  flow_cost_1_3  -1.0471975511965974
    zhead_1_3_10_0  flow_out_1_3_10  1
    zhead_1_3_10_0  flow_in_1_3_0  1
    zhead_1_3_10_0  flow_cost_1_3  -1.0471975511965974
    zhead_1_3_10_8  flow_out_1_3_10  1
    zhead_1_3_10_8  flow_in_1_3_8  1
    zhead_1_3_10_8  flow_cost_1_3  -1.0471975511965983
    zhead_1_3_10_9  flow_out_1_3_10  1
    zhead_1_3_10_9  flow_in_1_3_9  1
    zhead_1_3_10_9  flow_cost_1_3  -0.5235987755982991
    zhead_1_3_10_10  flow_out_1_3_10  1
    zhead_1_3_10_10  flow_in_1_3_10  1
    zhead_1_3_10_11  flow_out_1_3_10  1
    zhead_1_3_10_11  flow_in_1_3_11  1
    zhead_1_3_10_11  flow_cost_1_3  -0.5235987755982983
    zhead_1_3_11_0  flow_out_1_3_11  1
    zhead_1_3_11_0  flow_in_1_3_0  1
    zhead_1_3_11_0  flow_cost_1_3  -0.5235987755982991
    zhead_1_3_11_1  flow_out_1_3_11  1
    zhead_1_3_11_1  flow_in_1_3_1  1
    zhead_1_3_11_1  flow_cost_1_3  -1.0471975511965983
    zhead_1_3_11_9  flow_out_1_3_11  1
    zhead_1_3_11_9  flow_in_1_3_9  1
    zhead_1_3_11_9  flow_cost_1_3  -1.0471975511965974
    zhead_1_3_11_10  flow_out_1_3_11  1
    zhead_1_3_11_10  flow_in_1_3_10  1
    zhead_1_3_11_10  flow_cost_1_3  -0.5235987755982983
    zhead_1_3_11_11  flow_out_1_3_11  1
    zhead_1_3_11_11  flow_in_1_3_11  1
    dpsiabs_1_3  obj       0.1
    dpsiabs_1_3  flow_cost_1_3  1
    zhead_1_4_0_0  flow_out_1_4_0  1
    zhead_1_4_0_0  flow_in_1_4_0  1
    zhead_1_4_0_1  flow_out_1_4_0  1
    zhead_1_4_0_1  flow_in_1_4_1  1
    zhead_1_4_0_1  flow_cost_1_4  -0.5235987755982988
    zhead_1_4_0_2  flow_out_1_4_0  1
    zhead_1_4_0_2  flow_in_1_4_2  1
    zhead_1_4_0_2  flow_cost_1_4  -1.0471975511965976
    zhead_1_4_0_10  flow_out_1_4_0  1
    zhead_1_4_0_10  flow_in_1_4_10  1
    zhead_1_4_0_10  flow_cost_1_4  -1.0471975511965974
    zhead_1_4_0_11  flow_out_1_4_0  1
    zhead_1_4_0_11  flow_in_1_4_11  1
    zhead_1_4_0_11  flow_cost_1_4  -0.5235987755982991
    zhead_1_4_1_0  flow_out_1_4_1  1
    zhead_1_4_1_0  flow_in_1_4_0  1
    zhead_1_4_1_0  flow_cost_1_4  -0.5235987755982991
    zhead_1_4_1_1  flow_out_1_4_1  1
    zhead_1_4_1_1  flow_in_1_4_1  1
    zhead_1_4_1_2  flow_out_1_4_1  1
    zhead_1_4_1_2  flow_in_1_4_2  1
    zhead_1_4_1_2  flow_cost_1_4  -0.5235987755982988
    zhead_1_4_1_3  flow_out_1_4_1  1
    zhead_1_4_1_3  flow_in_1_4_3  1
    zhead_1_4_1_3  flow_cost_1_4  -1.0471975511965979
    zhead_1_4_1_11  flow_out_1_4_1  1
    zhead_1_4_1_11  flow_in_1_4_11  1
    zhead_1_4_1_11  flow_cost_1_4  -1.0471975511965983
    zhead_1_4_2_0  flow_out_1_4_2  1
    zhead_1_4_2_0  flow_in_1_4_0  1
    zhead_1_4_2_0  flow_cost_1_4  -1.0471975511965974
    zhead_1_4_2_1  flow_out_1_4_2  1
    zhead_1_4_2_1  flow_in_1_4_1  1
    zhead_1_4_2_1  flow_cost_1_4  -0.5235987755982991
    zhead_1_4_2_2  flow_out_1_4_2  1
    zhead_1_4_2_2  flow_in_1_4_2  1
    zhead_1_4_2_3  flow_out_1_4_2  1
    zhead_1_4_2_3  flow_in_1_4_3  1
    zhead_1_4_2_3  flow_cost_1_4  -0.5235987755982989
    zhead_1_4_2_4  flow_out_1_4_2  1
    zhead_1_4_2_4  flow_in_1_4_4  1
    zhead_1_4_2_4  flow_cost_1_4  -1.0471975511965976
    zhead_1_4_3_1  flow_out_1_4_3  1
    zhead_1_4_3_1  flow_in_1_4_1  1
    zhead_1_4_3_1  flow_cost_1_4  -1.0471975511965983
    zhead_1_4_3_2  flow_out_1_4_3  1
    zhead_1_4_3_2  flow_in_1_4_2  1
    zhead_1_4_3_2  flow_cost_1_4  -0.5235987755982991
    zhead_1_4_3_3  flow_out_1_4_3  1
    zhead_1_4_3_3  flow_in_1_4_3  1
    zhead_1_4_3_4  flow_out_1_4_3  1
    zhead_1_4_3_4  flow_in_1_4_4  1
    zhead_1_4_3_4  flow_cost_1_4  -0.5235987755982987
    zhead_1_4_3_5  flow_out_1_4_3  1
    zhead_1_4_3_5  flow_in_1_4_5  1
    zhead_1_4_3_5  flow_cost_1_4  -1.0471975511965979
    zhead_1_4_4_2  flow_out_1_4_4  1
    zhead_1_4_4_2  flow_in_1_4_2  1
    zhead_1_4_4_2  flow_cost_1_4  -1.0471975511965974
    zhead_1_4_4_3  flow_out_1_4_4  1
    zhead_1_4_4_3  flow_in_1_4_3  1
    zhead_1_4_4_3  flow_cost_1_4  -0.5235987755982983
    zhead_1_4_4_4  flow_out_1_4_4  1
    zhead_1_4_4_4  flow_in_1_4_4  1
    zhead_1_4_4_5  flow_out_1_4_4  1
    zhead_1_4_4_5  flow_in_1_4_5  1
    zhead_1_4_4_5  flow_cost_1_4  -0.5235987755982991
    zhead_1_4_4_6  flow_out_1_4_4  1
    zhead_1_4_4_6  flow_in_1_4_6  1
    zhead_1_4_4_6  flow_cost_1_4  -1.0471975511965979
    zhead_1_4_5_3  flow_out_1_4_5  1
    zhead_1_4_5_3  flow_in_1_4_3  1
    zhead_1_4_5_3  flow_cost_1_4  -1.0471975511965983
    zhead_1_4_5_4  flow_out_1_4_5  1
    zhead_1_4_5_4  flow_in_1_4_4  1
    zhead_1_4_5_4  flow_cost_1_4  -0.5235987755982991
    zhead_1_4_5_5  flow_out_1_4_5  1
    zhead_1_4_5_5  flow_in_1_4_5  1
    zhead_1_4_5_6  flow_out_1_4_5  1
    zhead_1_4_5_6  flow_in_1_4_6  1
    zhead_1_4_5_6  flow_cost_1_4  -0.5235987755982987
    zhead_1_4_5_7  flow_out_1_4_5  1
    zhead_1_4_5_7  flow_in_1_4_7  1
    zhead_1_4_5_7  flow_cost_1_4  -1.0471975511965974
    zhead_1_4_6_4  flow_out_1_4_6  1
    zhead_1_4_6_4  flow_in_1_4_4  1
    zhead_1_4_6_4  flow_cost_1_4  -1.0471975511965983
    zhead_1_4_6_5  flow_out_1_4_6  1
    zhead_1_4_6_5  flow_in_1_4_5  1
    zhead_1_4_6_5  flow_cost_1_4  -0.5235987755982983
    zhead_1_4_6_6  flow_out_1_4_6  1
    zhead_1_4_6_6  flow_in_1_4_6  1
    zhead_1_4_6_7  flow_out_1_4_6  1
    zhead_1_4_6_7  flow_in_1_4_7  1
    zhead_1_4_6_7  flow_cost_1_4  -0.5235987755982987
    zhead_1_4_6_8  flow_out_1_4_6  1
    zhead_1_4_6_8  flow_in_1_4_8  1
    zhead_1_4_6_8  flow_cost_1_4  -1.0471975511965974
    zhead_1_4_7_5  flow_out_1_4_7  1
    zhead_1_4_7_5  flow_in_1_4_5  1
    zhead_1_4_7_5  flow_cost_1_4  -1.0471975511965974
    zhead_1_4_7_6  flow_out_1_4_7  1
    zhead_1_4_7_6  flow_in_1_4_6  1
    zhead_1_4_7_6  flow_cost_1_4  -0.5235987755982983
    zhead_1_4_7_7  flow_out_1_4_7  1
    zhead_1_4_7_7  flow_in_1_4_7  1
    zhead_1_4_7_8  flow_out_1_4_7  1
    zhead_1_4_7_8  flow_in_1_4_8  1
    zhead_1_4_7_8  flow_cost_1_4  -0.5235987755982987
    zhead_1_4_7_9  flow_out_1_4_7  1
    zhead_1_4_7_9  flow_in_1_4_9  1
    zhead_1_4_7_9  flow_cost_1_4  -1.0471975511965979
    zhead_1_4_8_6  flow_out_1_4_8  1
    zhead_1_4_8_6  flow_in_1_4_6  1
    zhead_1_4_8_6  flow_cost_1_4  -1.0471975511965974
    zhead_1_4_8_7  flow_out_1_4_8  1
    zhead_1_4_8_7  flow_in_1_4_7  1
    zhead_1_4_8_7  flow_cost_1_4  -0.5235987755982983
    zhead_1_4_8_8  flow_out_1_4_8  1
    zhead_1_4_8_8  flow_in_1_4_8  1
    zhead_1_4_8_9  flow_out_1_4_8  1
    zhead_1_4_8_9  flow_in_1_4_9  1
    zhead_1_4_8_9  flow_cost_1_4  -0.5235987755982991
    zhead_1_4_8_10  flow_out_1_4_8  1
    zhead_1_4_8_10  flow_in_1_4_10  1
    zhead_1_4_8_10  flow_cost_1_4  -1.0471975511965983
    zhead_1_4_9_7  flow_out_1_4_9  1
    zhead_1_4_9_7  flow_in_1_4_7  1
    zhead_1_4_9_7  flow_cost_1_4  -1.0471975511965983
    zhead_1_4_9_8  flow_out_1_4_9  1
    zhead_1_4_9_8  flow_in_1_4_8  1
    zhead_1_4_9_8  flow_cost_1_4  -0.5235987755982991
    zhead_1_4_9_9  flow_out_1_4_9  1
    zhead_1_4_9_9  flow_in_1_4_9  1
    zhead_1_4_9_10  flow_out_1_4_9  1
    zhead_1_4_9_10  flow_in_1_4_10  1
    zhead_1_4_9_10  flow_cost_1_4  -0.5235987755982991
    zhead_1_4_9_11  flow_out_1_4_9  1
    zhead_1_4_9_11  flow_in_1_4_11  1
    zhead_1_4_9_11  flow_cost_1_4  -1.0471975511965974
    zhead_1_4_10_0  flow_out_1_4_10  1
    zhead_1_4_10_0  flow_in_1_4_0  1
    zhead_1_4_10_0  flow_cost_1_4  -1.0471975511965974
    zhead_1_4_10_8  flow_out_1_4_10  1
    zhead_1_4_10_8  flow_in_1_4_8  1
    zhead_1_4_10_8  flow_cost_1_4  -1.0471975511965983
    zhead_1_4_10_9  flow_out_1_4_10  1
    zhead_1_4_10_9  flow_in_1_4_9  1
    zhead_1_4_10_9  flow_cost_1_4  -0.5235987755982991
    zhead_1_4_10_10  flow_out_1_4_10  1
    zhead_1_4_10_10  flow_in_1_4_10  1
    zhead_1_4_10_11  flow_out_1_4_10  1
    zhead_1_4_10_11  flow_in_1_4_11  1
    zhead_1_4_10_11  flow_cost_1_4  -0.5235987755982983
    zhead_1_4_11_0  flow_out_1_4_11  1
    zhead_1_4_11_0  flow_in_1_4_0  1
    zhead_1_4_11_0  flow_cost_1_4  -0.5235987755982991
    zhead_1_4_11_1  flow_out_1_4_11  1
    zhead_1_4_11_1  flow_in_1_4_1  1
    zhead_1_4_11_1  flow_cost_1_4  -1.0471975511965983
    zhead_1_4_11_9  flow_out_1_4_11  1
    zhead_1_4_11_9  flow_in_1_4_9  1
    zhead_1_4_11_9  flow_cost_1_4  -1.0471975511965974
    zhead_1_4_11_10  flow_out_1_4_11  1
    zhead_1_4_11_10  flow_in_1_4_10  1
    zhead_1_4_11_10  flow_cost_1_4  -0.5235987755982983
    zhead_1_4_11_11  flow_out_1_4_11  1
    zhead_1_4_11_11  flow_in_1_4_11  1
    dpsiabs_1_4  obj       0.1
    dpsiabs_1_4  flow_cost_1_4  1
    zhead_1_5_0_0  flow_out_1_5_0  1
    zhead_1_5_0_0  flow_in_1_5_0  1
    zhead_1_5_0_1  flow_out_1_5_0  1
    zhead_1_5_0_1  flow_in_1_5_1  1
    zhead_1_5_0_1  flow_cost_1_5  -0.5235987755982988
    zhead_1_5_0_2  flow_out_1_5_0  1
    zhead_1_5_0_2  flow_in_1_5_2  1
    zhead_1_5_0_2  flow_cost_1_5  -1.0471975511965976
    zhead_1_5_0_10  flow_out_1_5_0  1
    zhead_1_5_0_10  flow_in_1_5_10  1
    zhead_1_5_0_10  flow_cost_1_5  -1.0471975511965974
    zhead_1_5_0_11  flow_out_1_5_0  1
    zhead_1_5_0_11  flow_in_1_5_11  1
    zhead_1_5_0_11  flow_cost_1_5  -0.5235987755982991
    zhead_1_5_1_0  flow_out_1_5_1  1
    zhead_1_5_1_0  flow_in_1_5_0  1
    zhead_1_5_1_0  flow_cost_1_5  -0.5235987755982991
    zhead_1_5_1_1  flow_out_1_5_1  1
    zhead_1_5_1_1  flow_in_1_5_1  1
    zhead_1_5_1_2  flow_out_1_5_1  1
    zhead_1_5_1_2  flow_in_1_5_2  1
    zhead_1_5_1_2  flow_cost_1_5  -0.5235987755982988
    zhead_1_5_1_3  flow_out_1_5_1  1
    zhead_1_5_1_3  flow_in_1_5_3  1
    zhead_1_5_1_3  flow_cost_1_5  -1.0471975511965979
    zhead_1_5_1_11  flow_out_1_5_1  1
    zhead_1_5_1_11  flow_in_1_5_11  1
    zhead_1_5_1_11  flow_cost_1_5  -1.0471975511965983
    zhead_1_5_2_0  flow_out_1_5_2  1
    zhead_1_5_2_0  flow_in_1_5_0  1
    zhead_1_5_2_0  flow_cost_1_5  -1.0471975511965974
    zhead_1_5_2_1  flow_out_1_5_2  1
    zhead_1_5_2_1  flow_in_1_5_1  1
    zhead_1_5_2_1  flow_cost_1_5  -0.5235987755982991
    zhead_1_5_2_2  flow_out_1_5_2  1
    zhead_1_5_2_2  flow_in_1_5_2  1
    zhead_1_5_2_3  flow_out_1_5_2  1
    zhead_1_5_2_3  flow_in_1_5_3  1
    zhead_1_5_2_3  flow_cost_1_5  -0.5235987755982989
    zhead_1_5_2_4  flow_out_1_5_2  1
    zhead_1_5_2_4  flow_in_1_5_4  1
    zhead_1_5_2_4  flow_cost_1_5  -1.0471975511965976
    zhead_1_5_3_1  flow_out_1_5_3  1
    zhead_1_5_3_1  flow_in_1_5_1  1
    zhead_1_5_3_1  flow_cost_1_5  -1.0471975511965983
    zhead_1_5_3_2  flow_out_1_5_3  1
    zhead_1_5_3_2  flow_in_1_5_2  1
    zhead_1_5_3_2  flow_cost_1_5  -0.5235987755982991
    zhead_1_5_3_3  flow_out_1_5_3  1
    zhead_1_5_3_3  flow_in_1_5_3  1
    zhead_1_5_3_4  flow_out_1_5_3  1
    zhead_1_5_3_4  flow_in_1_5_4  1
    zhead_1_5_3_4  flow_cost_1_5  -0.5235987755982987
    zhead_1_5_3_5  flow_out_1_5_3  1
    zhead_1_5_3_5  flow_in_1_5_5  1
    zhead_1_5_3_5  flow_cost_1_5  -1.0471975511965979
    zhead_1_5_4_2  flow_out_1_5_4  1
    zhead_1_5_4_2  flow_in_1_5_2  1
    zhead_1_5_4_2  flow_cost_1_5  -1.0471975511965974
    zhead_1_5_4_3  flow_out_1_5_4  1
    zhead_1_5_4_3  flow_in_1_5_3  1
    zhead_1_5_4_3  flow_cost_1_5  -0.5235987755982983
    zhead_1_5_4_4  flow_out_1_5_4  1
    zhead_1_5_4_4  flow_in_1_5_4  1
    zhead_1_5_4_5  flow_out_1_5_4  1
    zhead_1_5_4_5  flow_in_1_5_5  1
    zhead_1_5_4_5  flow_cost_1_5  -0.5235987755982991
    zhead_1_5_4_6  flow_out_1_5_4  1
    zhead_1_5_4_6  flow_in_1_5_6  1
    zhead_1_5_4_6  flow_cost_1_5  -1.0471975511965979
    zhead_1_5_5_3  flow_out_1_5_5  1
    zhead_1_5_5_3  flow_in_1_5_3  1
    zhead_1_5_5_3  flow_cost_1_5  -1.0471975511965983
    zhead_1_5_5_4  flow_out_1_5_5  1
    zhead_1_5_5_4  flow_in_1_5_4  1
    zhead_1_5_5_4  flow_cost_1_5  -0.5235987755982991
    zhead_1_5_5_5  flow_out_1_5_5  1
    zhead_1_5_5_5  flow_in_1_5_5  1
    zhead_1_5_5_6  flow_out_1_5_5  1
    zhead_1_5_5_6  flow_in_1_5_6  1
    zhead_1_5_5_6  flow_cost_1_5  -0.5235987755982987
    zhead_1_5_5_7  flow_out_1_5_5  1
    zhead_1_5_5_7  flow_in_1_5_7  1
    zhead_1_5_5_7  flow_cost_1_5  -1.0471975511965974
    zhead_1_5_6_4  flow_out_1_5_6  1
    zhead_1_5_6_4  flow_in_1_5_4  1
    zhead_1_5_6_4  flow_cost_1_5  -1.0471975511965983
    zhead_1_5_6_5  flow_out_1_5_6  1
    zhead_1_5_6_5  flow_in_1_5_5  1
    zhead_1_5_6_5  flow_cost_1_5  -0.5235987755982983
    zhead_1_5_6_6  flow_out_1_5_6  1
    zhead_1_5_6_6  flow_in_1_5_6  1
    zhead_1_5_6_7  flow_out_1_5_6  1
    zhead_1_5_6_7  flow_in_1_5_7  1
    zhead_1_5_6_7  flow_cost_1_5  -0.5235987755982987
    zhead_1_5_6_8  flow_out_1_5_6  1
    zhead_1_5_6_8  flow_in_1_5_8  1
    zhead_1_5_6_8  flow_cost_1_5  -1.0471975511965974
    zhead_1_5_7_5  flow_out_1_5_7  1
    zhead_1_5_7_5  flow_in_1_5_5  1
    zhead_1_5_7_5  flow_cost_1_5  -1.0471975511965974
    zhead_1_5_7_6  flow_out_1_5_7  1
    zhead_1_5_7_6  flow_in_1_5_6  1
    zhead_1_5_7_6  flow_cost_1_5  -0.5235987755982983
    zhead_1_5_7_7  flow_out_1_5_7  1
    zhead_1_5_7_7  flow_in_1_5_7  1
    zhead_1_5_7_8  flow_out_1_5_7  1
    zhead_1_5_7_8  flow_in_1_5_8  1
    zhead_1_5_7_8  flow_cost_1_5  -0.5235987755982987
    zhead_1_5_7_9  flow_out_1_5_7  1
    zhead_1_5_7_9  flow_in_1_5_9  1
    zhead_1_5_7_9  flow_cost_1_5  -1.0471975511965979
    zhead_1_5_8_6  flow_out_1_5_8  1
    zhead_1_5_8_6  flow_in_1_5_6  1
    zhead_1_5_8_6  flow_cost_1_5  -1.0471975511965974
    zhead_1_5_8_7  flow_out_1_5_8  1
    zhead_1_5_8_7  flow_in_1_5_7  1
    zhead_1_5_8_7  flow_cost_1_5  -0.5235987755982983
    zhead_1_5_8_8  flow_out_1_5_8  1
    zhead_1_5_8_8  flow_in_1_5_8  1
    zhead_1_5_8_9  flow_out_1_5_8  1
    zhead_1_5_8_9  flow_in_1_5_9  1
    zhead_1_5_8_9  flow_cost_1_5  -0.5235987755982991
    zhead_1_5_8_10  flow_out_1_5_8  1
    zhead_1_5_8_10  flow_in_1_5_10  1
    zhead_1_5_8_10  flow_cost_1_5  -1.0471975511965983
    zhead_1_5_9_7  flow_out_1_5_9  1
    zhead_1_5_9_7  flow_in_1_5_7  1
    zhead_1_5_9_7  flow_cost_1_5  -1.0471975511965983
    zhead_1_5_9_8  flow_out_1_5_9  1
    zhead_1_5_9_8  flow_in_1_5_8  1
    zhead_1_5_9_8  flow_cost_1_5  -0.5235987755982991
    zhead_1_5_9_9  flow_out_1_5_9  1
    zhead_1_5_9_9  flow_in_1_5_9  1
    zhead_1_5_9_10  flow_out_1_5_9  1
    zhead_1_5_9_10  flow_in_1_5_10  1
    zhead_1_5_9_10  flow_cost_1_5  -0.5235987755982991
    zhead_1_5_9_11  flow_out_1_5_9  1
    zhead_1_5_9_11  flow_in_1_5_11  1
    zhead_1_5_9_11  flow_cost_1_5  -1.0471975511965974
    zhead_1_5_10_0  flow_out_1_5_10  1
    zhead_1_5_10_0  flow_in_1_5_0  1
    zhead_1_5_10_0  flow_cost_1_5  -1.0471975511965974
    zhead_1_5_10_8  flow_out_1_5_10  1
    zhead_1_5_10_8  flow_in_1_5_8  1
    zhead_1_5_10_8  flow_cost_1_5  -1.0471975511965983
    zhead_1_5_10_9  flow_out_1_5_10  1
    zhead_1_5_10_9  flow_in_1_5_9  1
    zhead_1_5_10_9  flow_cost_1_5  -0.5235987755982991
    zhead_1_5_10_10  flow_out_1_5_10  1
    zhead_1_5_10_10  flow_in_1_5_10  1
    zhead_1_5_10_11  flow_out_1_5_10  1
    zhead_1_5_10_11  flow_in_1_5_11  1
    zhead_1_5_10_11  flow_cost_1_5  -0.5235987755982983
    zhead_1_5_11_0  flow_out_1_5_11  1
    zhead_1_5_11_0  flow_in_1_5_0  1
    zhead_1_5_11_0  flow_cost_1_5  -0.5235987755982991
    zhead_1_5_11_1  flow_out_1_5_11  1
    zhead_1_5_11_1  flow_in_1_5_1  1
    zhead_1_5_11_1  flow_cost_1_5  -1.0471975511965983
    zhead_1_5_11_9  flow_out_1_5_11  1
    zhead_1_5_11_9  flow_in_1_5_9  1
    zhead_1_5_11_9  flow_cost_1_5  -1.0471975511965974
    zhead_1_5_11_10  flow_out_1_5_11  1
    zhead_1_5_11_10  flow_in_1_5_10  1
    zhead_1_5_11_10  flow_cost_1_5  -0.5235987755982983
    zhead_1_5_11_11  flow_out_1_5_11  1
    zhead_1_5_11_11  flow_in_1_5_11  1
    dpsiabs_1_5  obj       0.1
    dpsiabs_1_5  flow_cost_1_5  1
    zhead_1_6_0_0  flow_out_1_6_0  1
    zhead_1_6_0_0  flow_in_1_6_0  1
    zhead_1_6_0_1  flow_out_1_6_0  1
    zhead_1_6_0_1  flow_in_1_6_1  1
    zhead_1_6_0_1  flow_cost_1_6  -0.5235987755982988
    zhead_1_6_0_2  flow_out_1_6_0  1
    zhead_1_6_0_2  flow_in_1_6_2  1
    zhead_1_6_0_2  flow_cost_1_6  -1.0471975511965976
    zhead_1_6_0_10  flow_out_1_6_0  1
    zhead_1_6_0_10  flow_in_1_6_10  1
    zhead_1_6_0_10  flow_cost_1_6  -1.0471975511965974
    zhead_1_6_0_11  flow_out_1_6_0  1
    zhead_1_6_0_11  flow_in_1_6_11  1
    zhead_1_6_0_11  flow_cost_1_6  -0.5235987755982991
    zhead_1_6_1_0  flow_out_1_6_1  1
    zhead_1_6_1_0  flow_in_1_6_0  1
    zhead_1_6_1_0  flow_cost_1_6  -0.5235987755982991
    zhead_1_6_1_1  flow_out_1_6_1  1
    zhead_1_6_1_1  flow_in_1_6_1  1
    zhead_1_6_1_2  flow_out_1_6_1  1
    zhead_1_6_1_2  flow_in_1_6_2  1
    zhead_1_6_1_2  flow_cost_1_6  -0.5235987755982988
    zhead_1_6_1_3  flow_out_1_6_1  1
    zhead_1_6_1_3  flow_in_1_6_3  1
    zhead_1_6_1_3  flow_cost_1_6  -1.0471975511965979
    zhead_1_6_1_11  flow_out_1_6_1  1
    zhead_1_6_1_11  flow_in_1_6_11  1
    zhead_1_6_1_11  flow_cost_1_6  -1.0471975511965983
    zhead_1_6_2_0  flow_out_1_6_2  1
    zhead_1_6_2_0  flow_in_1_6_0  1
    zhead_1_6_2_0  flow_cost_1_6  -1.0471975511965974
    zhead_1_6_2_1  flow_out_1_6_2  1
    zhead_1_6_2_1  flow_in_1_6_1  1
    zhead_1_6_2_1  flow_cost_1_6  -0.5235987755982991
    zhead_1_6_2_2  flow_out_1_6_2  1
    zhead_1_6_2_2  flow_in_1_6_2  1
    zhead_1_6_2_3  flow_out_1_6_2  1
    zhead_1_6_2_3  flow_in_1_6_3  1
    zhead_1_6_2_3  flow_cost_1_6  -0.5235987755982989
    zhead_1_6_2_4  flow_out_1_6_2  1
    zhead_1_6_2_4  flow_in_1_6_4  1
    zhead_1_6_2_4  flow_cost_1_6  -1.0471975511965976
    zhead_1_6_3_1  flow_out_1_6_3  1
    zhead_1_6_3_1  flow_in_1_6_1  1
    zhead_1_6_3_1  flow_cost_1_6  -1.0471975511965983
    zhead_1_6_3_2  flow_out_1_6_3  1
    zhead_1_6_3_2  flow_in_1_6_2  1
    zhead_1_6_3_2  flow_cost_1_6  -0.5235987755982991
    zhead_1_6_3_3  flow_out_1_6_3  1
    zhead_1_6_3_3  flow_in_1_6_3  1
    zhead_1_6_3_4  flow_out_1_6_3  1
    zhead_1_6_3_4  flow_in_1_6_4  1
    zhead_1_6_3_4  flow_cost_1_6  -0.5235987755982987
    zhead_1_6_3_5  flow_out_1_6_3  1
    zhead_1_6_3_5  flow_in_1_6_5  1
    zhead_1_6_3_5  flow_cost_1_6  -1.0471975511965979
    zhead_1_6_4_2  flow_out_1_6_4  1
    zhead_1_6_4_2  flow_in_1_6_2  1
    zhead_1_6_4_2  flow_cost_1_6  -1.0471975511965974
    zhead_1_6_4_3  flow_out_1_6_4  1
    zhead_1_6_4_3  flow_in_1_6_3  1
    zhead_1_6_4_3  flow_cost_1_6  -0.5235987755982983
    zhead_1_6_4_4  flow_out_1_6_4  1
    zhead_1_6_4_4  flow_in_1_6_4  1
    zhead_1_6_4_5  flow_out_1_6_4  1
    zhead_1_6_4_5  flow_in_1_6_5  1
    zhead_1_6_4_5  flow_cost_1_6  -0.5235987755982991
    zhead_1_6_4_6  flow_out_1_6_4  1
    zhead_1_6_4_6  flow_in_1_6_6  1
    zhead_1_6_4_6  flow_cost_1_6  -1.0471975511965979
    zhead_1_6_5_3  flow_out_1_6_5  1
    zhead_1_6_5_3  flow_in_1_6_3  1
    zhead_1_6_5_3  flow_cost_1_6  -1.0471975511965983
    zhead_1_6_5_4  flow_out_1_6_5  1
    zhead_1_6_5_4  flow_in_1_6_4  1
    zhead_1_6_5_4  flow_cost_1_6  -0.5235987755982991
    zhead_1_6_5_5  flow_out_1_6_5  1
    zhead_1_6_5_5  flow_in_1_6_5  1
    zhead_1_6_5_6  flow_out_1_6_5  1
    zhead_1_6_5_6  flow_in_1_6_6  1
    zhead_1_6_5_6  flow_cost_1_6  -0.5235987755982987
    zhead_1_6_5_7  flow_out_1_6_5  1
    zhead_1_6_5_7  flow_in_1_6_7  1
    zhead_1_6_5_7  flow_cost_1_6  -1.0471975511965974
    zhead_1_6_6_4  flow_out_1_6_6  1
    zhead_1_6_6_4  flow_in_1_6_4  1
    zhead_1_6_6_4  flow_cost_1_6  -1.0471975511965983
    zhead_1_6_6_5  flow_out_1_6_6  1
    zhead_1_6_6_5  flow_in_1_6_5  1
    zhead_1_6_6_5  flow_cost_1_6  -0.5235987755982983
    zhead_1_6_6_6  flow_out_1_6_6  1
    zhead_1_6_6_6  flow_in_1_6_6  1
    zhead_1_6_6_7  flow_out_1_6_6  1
    zhead_1_6_6_7  flow_in_1_6_7  1
    zhead_1_6_6_7  flow_cost_1_6  -0.5235987755982987
    zhead_1_6_6_8  flow_out_1_6_6  1
    zhead_1_6_6_8  flow_in_1_6_8  1
    zhead_1_6_6_8  flow_cost_1_6  -1.0471975511965974
    zhead_1_6_7_5  flow_out_1_6_7  1
    zhead_1_6_7_5  flow_in_1_6_5  1
    zhead_1_6_7_5  flow_cost_1_6  -1.0471975511965974
    zhead_1_6_7_6  flow_out_1_6_7  1
    zhead_1_6_7_6  flow_in_1_6_6  1
    zhead_1_6_7_6  flow_cost_1_6  -0.5235987755982983
    zhead_1_6_7_7  flow_out_1_6_7  1
    zhead_1_6_7_7  flow_in_1_6_7  1
    zhead_1_6_7_8  flow_out_1_6_7  1
    zhead_1_6_7_8  flow_in_1_6_8  1
    zhead_1_6_7_8  flow_cost_1_6  -0.5235987755982987
    zhead_1_6_7_9  flow_out_1_6_7  1
    zhead_1_6_7_9  flow_in_1_6_9  1
    zhead_1_6_7_9  flow_cost_1_6  -1.0471975511965979
    zhead_1_6_8_6  flow_out_1_6_8  1
    zhead_1_6_8_6  flow_in_1_6_6  1
    zhead_1_6_8_6  flow_cost_1_6  -1.0471975511965974
    zhead_1_6_8_7  flow_out_1_6_8  1
    zhead_1_6_8_7  flow_in_1_6_7  1
    zhead_1_6_8_7  flow_cost_1_6  -0.5235987755982983
    zhead_1_6_8_8  flow_out_1_6_8  1
    zhead_1_6_8_8  flow_in_1_6_8  1
    zhead_1_6_8_9  flow_out_1_6_8  1
    zhead_1_6_8_9  flow_in_1_6_9  1
    zhead_1_6_8_9  flow_cost_1_6  -0.5235987755982991
    zhead_1_6_8_10  flow_out_1_6_8  1
    zhead_1_6_8_10  flow_in_1_6_10  1
    zhead_1_6_8_10  flow_cost_1_6  -1.0471975511965983
    zhead_1_6_9_7  flow_out_1_6_9  1
    zhead_1_6_9_7  flow_in_1_6_7  1
    zhead_1_6_9_7  flow_cost_1_6  -1.0471975511965983
    zhead_1_6_9_8  flow_out_1_6_9  1
    zhead_1_6_9_8  flow_in_1_6_8  1
    zhead_1_6_9_8  flow_cost_1_6  -0.5235987755982991
    zhead_1_6_9_9  flow_out_1_6_9  1
    zhead_1_6_9_9  flow_in_1_6_9  1
    zhead_1_6_9_10  flow_out_1_6_9  1
    zhead_1_6_9_10  flow_in_1_6_10  1
    zhead_1_6_9_10  flow_cost_1_6  -0.5235987755982991
    zhead_1_6_9_11  flow_out_1_6_9  1
    zhead_1_6_9_11  flow_in_1_6_11  1
    zhead_1_6_9_11  flow_cost_1_6  -1.0471975511965974
    zhead_1_6_10_0  flow_out_1_6_10  1
    zhead_1_6_10_0  flow_in_1_6_0  1
    zhead_1_6_10_0  flow_cost_1_6  -1.0471975511965974
    zhead_1_6_10_8  flow_out_1_6_10  1
    zhead_1_6_10_8  flow_in_1_6_8  1
    zhead_1_6_10_8  flow_cost_1_6  -1.0471975511965983
    zhead_1_6_10_9  flow_out_1_6_10  1
    zhead_1_6_10_9  flow_in_1_6_9  1
    zhead_1_6_10_9  flow_cost_1_6  -0.5235987755982991
    zhead_1_6_10_10  flow_out_1_6_10  1
    zhead_1_6_10_10  flow_in_1_6_10  1
    zhead_1_6_10_11  flow_out_1_6_10  1
    zhead_1_6_10_11  flow_in_1_6_11  1
    zhead_1_6_10_11  flow_cost_1_6  -0.5235987755982983
    zhead_1_6_11_0  flow_out_1_6_11  1
    zhead_1_6_11_0  flow_in_1_6_0  1
    zhead_1_6_11_0  flow_cost_1_6  -0.5235987755982991
    zhead_1_6_11_1  flow_out_1_6_11  1
    zhead_1_6_11_1  flow_in_1_6_1  1
    zhead_1_6_11_1  flow_cost_1_6  -1.0471975511965983
    zhead_1_6_11_9  flow_out_1_6_11  1
    zhead_1_6_11_9  flow_in_1_6_9  1
    zhead_1_6_11_9  flow_cost_1_6  -1.0471975511965974
    zhead_1_6_11_10  flow_out_1_6_11  1
    zhead_1_6_11_10  flow_in_1_6_10  1
    zhead_1_6_11_10  flow_cost_1_6  -0.5235987755982983
    zhead_1_6_11_11  flow_out_1_6_11  1
    zhead_1_6_11_11  flow_in_1_6_11  1
    dpsiabs_1_6  obj       0.1
    dpsiabs_1_6  flow_cost_1_6  1
    zhead_1_7_0_0  flow_out_1_7_0  1
    zhead_1_7_0_0  flow_in_1_7_0  1
    zhead_1_7_0_1  flow_out_1_7_0  1
    zhead_1_7_0_1  flow_in_1_7_1  1
    zhead_1_7_0_1  flow_cost_1_7  -0.5235987755982988
    zhead_1_7_0_2  flow_out_1_7_0  1
    zhead_1_7_0_2  flow_in_1_7_2  1
    zhead_1_7_0_2  flow_cost_1_7  -1.0471975511965976
    zhead_1_7_0_10  flow_out_1_7_0  1
    zhead_1_7_0_10  flow_in_1_7_10  1
    zhead_1_7_0_10  flow_cost_1_7  -1.0471975511965974
    zhead_1_7_0_11  flow_out_1_7_0  1
    zhead_1_7_0_11  flow_in_1_7_11  1
    zhead_1_7_0_11  flow_cost_1_7  -0.5235987755982991
    zhead_1_7_1_0  flow_out_1_7_1  1
    zhead_1_7_1_0  flow_in_1_7_0  1
    zhead_1_7_1_0  flow_cost_1_7  -0.5235987755982991
    zhead_1_7_1_1  flow_out_1_7_1  1
    zhead_1_7_1_1  flow_in_1_7_1  1
    zhead_1_7_1_2  flow_out_1_7_1  1
    zhead_1_7_1_2  flow_in_1_7_2  1
    zhead_1_7_1_2  flow_cost_1_7  -0.5235987755982988
    zhead_1_7_1_3  flow_out_1_7_1  1
    zhead_1_7_1_3  flow_in_1_7_3  1
    zhead_1_7_1_3  flow_cost_1_7  -1.0471975511965979
    zhead_1_7_1_11  flow_out_1_7_1  1
    zhead_1_7_1_11  flow_in_1_7_11  1
    zhead_1_7_1_11  flow_cost_1_7  -1.0471975511965983
    zhead_1_7_2_0  flow_out_1_7_2  1
    zhead_1_7_2_0  flow_in_1_7_0  1
    zhead_1_7_2_0  flow_cost_1_7  -1.0471975511965974
    zhead_1_7_2_1  flow_out_1_7_2  1
    zhead_1_7_2_1  flow_in_1_7_1  1
    zhead_1_7_2_1  flow_cost_1_7  -0.5235987755982991
    zhead_1_7_2_2  flow_out_1_7_2  1
    zhead_1_7_2_2  flow_in_1_7_2  1
    zhead_1_7_2_3  flow_out_1_7_2  1
    zhead_1_7_2_3  flow_in_1_7_3  1
    zhead_1_7_2_3  flow_cost_1_7  -0.5235987755982989
    zhead_1_7_2_4  flow_out_1_7_2  1
    zhead_1_7_2_4  flow_in_1_7_4  1
    zhead_1_7_2_4  flow_cost_1_7  -1.0471975511965976
    zhead_1_7_3_1  flow_out_1_7_3  1
    zhead_1_7_3_1  flow_in_1_7_1  1
    zhead_1_7_3_1  flow_cost_1_7  -1.0471975511965983
    zhead_1_7_3_2  flow_out_1_7_3  1
    zhead_1_7_3_2  flow_in_1_7_2  1
    zhead_1_7_3_2  flow_cost_1_7  -0.5235987755982991
    zhead_1_7_3_3  flow_out_1_7_3  1
    zhead_1_7_3_3  flow_in_1_7_3  1
    zhead_1_7_3_4  flow_out_1_7_3  1
    zhead_1_7_3_4  flow_in_1_7_4  1
    zhead_1_7_3_4  flow_cost_1_7  -0.5235987755982987
    zhead_1_7_3_5  flow_out_1_7_3  1
    zhead_1_7_3_5  flow_in_1_7_5  1
    zhead_1_7_3_5  flow_cost_1_7  -1.0471975511965979
    zhead_1_7_4_2  flow_out_1_7_4  1
    zhead_1_7_4_2  flow_in_1_7_2  1
    zhead_1_7_4_2  flow_cost_1_7  -1.0471975511965974
    zhead_1_7_4_3  flow_out_1_7_4  1
    zhead_1_7_4_3  flow_in_1_7_3  1
    zhead_1_7_4_3  flow_cost_1_7  -0.5235987755982983
    zhead_1_7_4_4  flow_out_1_7_4  1
    zhead_1_7_4_4  flow_in_1_7_4  1
    zhead_1_7_4_5  flow_out_1_7_4  1
    zhead_1_7_4_5  flow_in_1_7_5  1
    zhead_1_7_4_5  flow_cost_1_7  -0.5235987755982991
    zhead_1_7_4_6  flow_out_1_7_4  1
    zhead_1_7_4_6  flow_in_1_7_6  1
    zhead_1_7_4_6  flow_cost_1_7  -1.0471975511965979
    zhead_1_7_5_3  flow_out_1_7_5  1
    zhead_1_7_5_3  flow_in_1_7_3  1
    zhead_1_7_5_3  flow_cost_1_7  -1.0471975511965983
    zhead_1_7_5_4  flow_out_1_7_5  1
    zhead_1_7_5_4  flow_in_1_7_4  1
    zhead_1_7_5_4  flow_cost_1_7  -0.5235987755982991
    zhead_1_7_5_5  flow_out_1_7_5  1
    zhead_1_7_5_5  flow_in_1_7_5  1
    zhead_1_7_5_6  flow_out_1_7_5  1
    zhead_1_7_5_6  flow_in_1_7_6  1
    zhead_1_7_5_6  flow_cost_1_7  -0.5235987755982987
    zhead_1_7_5_7  flow_out_1_7_5  1
    zhead_1_7_5_7  flow_in_1_7_7  1
    zhead_1_7_5_7  flow_cost_1_7  -1.0471975511965974
    zhead_1_7_6_4  flow_out_1_7_6  1
    zhead_1_7_6_4  flow_in_1_7_4  1
    zhead_1_7_6_4  flow_cost_1_7  -1.0471975511965983
    zhead_1_7_6_5  flow_out_1_7_6  1
    zhead_1_7_6_5  flow_in_1_7_5  1
    zhead_1_7_6_5  flow_cost_1_7  -0.5235987755982983
    zhead_1_7_6_6  flow_out_1_7_6  1
    zhead_1_7_6_6  flow_in_1_7_6  1
    zhead_1_7_6_7  flow_out_1_7_6  1
    zhead_1_7_6_7  flow_in_1_7_7  1
    zhead_1_7_6_7  flow_cost_1_7  -0.5235987755982987
    zhead_1_7_6_8  flow_out_1_7_6  1
    zhead_1_7_6_8  flow_in_1_7_8  1
    zhead_1_7_6_8  flow_cost_1_7  -1.0471975511965974
    zhead_1_7_7_5  flow_out_1_7_7  1
    zhead_1_7_7_5  flow_in_1_7_5  1
    zhead_1_7_7_5  flow_cost_1_7  -1.0471975511965974
    zhead_1_7_7_6  flow_out_1_7_7  1
    zhead_1_7_7_6  flow_in_1_7_6  1
    zhead_1_7_7_6  flow_cost_1_7  -0.5235987755982983
    zhead_1_7_7_7  flow_out_1_7_7  1
    zhead_1_7_7_7  flow_in_1_7_7  1
    zhead_1_7_7_8  flow_out_1_7_7  1
    zhead_1_7_7_8  flow_in_1_7_8  1
    zhead_1_7_7_8  flow_cost_1_7  -0.5235987755982987
    zhead_1_7_7_9  flow_out_1_7_7  1
    zhead_1_7_7_9  flow_in_1_7_9  1
    zhead_1_7_7_9  flow_cost_1_7  -1.0471975511965979
    zhead_1_7_8_6  flow_out_1_7_8  1
    zhead_1_7_8_6  flow_in_1_7_6  1
    zhead_1_7_8_6  flow_cost_1_7  -1.0471975511965974
    zhead_1_7_8_7  flow_out_1_7_8  1
    zhead_1_7_8_7  flow_in_1_7_7  1
    zhead_1_7_8_7  flow_cost_1_7  -0.5235987755982983
    zhead_1_7_8_8  flow_out_1_7_8  1
    zhead_1_7_8_8  flow_in_1_7_8  1
    zhead_1_7_8_9  flow_out_1_7_8  1
    zhead_1_7_8_9  flow_in_1_7_9  1
    zhead_1_7_8_9  flow_cost_1_7  -0.5235987755982991
    zhead_1_7_8_10  flow_out_1_7_8  1
    zhead_1_7_8_10  flow_in_1_7_10  1
    zhead_1_7_8_10  flow_cost_1_7  -1.0471975511965983
    zhead_1_7_9_7  flow_out_1_7_9  1
    zhead_1_7_9_7  flow_in_1_7_7  1
    zhead_1_7_9_7  flow_cost_1_7  -1.0471975511965983
    zhead_1_7_9_8  flow_out_1_7_9  1
    zhead_1_7_9_8  flow_in_1_7_8  1
    zhead_1_7_9_8  flow_cost_1_7  -0.5235987755982991
    zhead_1_7_9_9  flow_out_1_7_9  1
    zhead_1_7_9_9  flow_in_1_7_9  1
    zhead_1_7_9_10  flow_out_1_7_9  1
    zhead_1_7_9_10  flow_in_1_7_10  1
    zhead_1_7_9_10  flow_cost_1_7  -0.5235987755982991
    zhead_1_7_9_11  flow_out_1_7_9  1
    zhead_1_7_9_11  flow_in_1_7_11  1
    zhead_1_7_9_11  flow_cost_1_7  -1.0471975511965974
    zhead_1_7_10_0  flow_out_1_7_10  1
    zhead_1_7_10_0  flow_in_1_7_0  1
    zhead_1_7_10_0  flow_cost_1_7  -1.0471975511965974
    zhead_1_7_10_8  flow_out_1_7_10  1
    zhead_1_7_10_8  flow_in_1_7_8  1
    zhead_1_7_10_8  flow_cost_1_7  -1.0471975511965983
    zhead_1_7_10_9  flow_out_1_7_10  1
    zhead_1_7_10_9  flow_in_1_7_9  1
    zhead_1_7_10_9  flow_cost_1_7  -0.5235987755982991
    zhead_1_7_10_10  flow_out_1_7_10  1
    zhead_1_7_10_10  flow_in_1_7_10  1
    zhead_1_7_10_11  flow_out_1_7_10  1
    zhead_1_7_10_11  flow_in_1_7_11  1
    zhead_1_7_10_11  flow_cost_1_7  -0.5235987755982983
    zhead_1_7_11_0  flow_out_1_7_11  1
    zhead_1_7_11_0  flow_in_1_7_0  1
    zhead_1_7_11_0  flow_cost_1_7  -0.5235987755982991
    zhead_1_7_11_1  flow_out_1_7_11  1
    zhead_1_7_11_1  flow_in_1_7_1  1
    zhead_1_7_11_1  flow_cost_1_7  -1.0471975511965983
    zhead_1_7_11_9  flow_out_1_7_11  1
    zhead_1_7_11_9  flow_in_1_7_9  1
    zhead_1_7_11_9  flow_cost_1_7  -1.0471975511965974
    zhead_1_7_11_10  flow_out_1_7_11  1
    zhead_1_7_11_10  flow_in_1_7_10  1
    zhead_1_7_11_10  flow_cost_1_7  -0.5235987755982983
    zhead_1_7_11_11  flow_out_1_7_11  1
    zhead_1_7_11_11  flow_in_1_7_11  1
    dpsiabs_1_7  obj       0.1
    dpsiabs_1_7  flow_cost_1_7  1
    zhead_1_8_0_0  flow_out_1_8_0  1
    zhead_1_8_0_0  flow_in_1_8_0  1
    zhead_1_8_0_1  flow_out_1_8_0  1
    zhead_1_8_0_1  flow_in_1_8_1  1
    zhead_1_8_0_1  flow_cost_1_8  -0.5235987755982988
    zhead_1_8_0_2  flow_out_1_8_0  1
    zhead_1_8_0_2  flow_in_1_8_2  1
    zhead_1_8_0_2  flow_cost_1_8  -1.0471975511965976
    zhead_1_8_0_10  flow_out_1_8_0  1
    zhead_1_8_0_10  flow_in_1_8_10  1
    zhead_1_8_0_10  flow_cost_1_8  -1.0471975511965974
    zhead_1_8_0_11  flow_out_1_8_0  1
    zhead_1_8_0_11  flow_in_1_8_11  1
    zhead_1_8_0_11  flow_cost_1_8  -0.5235987755982991
    zhead_1_8_1_0  flow_out_1_8_1  1
    zhead_1_8_1_0  flow_in_1_8_0  1
    zhead_1_8_1_0  flow_cost_1_8  -0.5235987755982991
    zhead_1_8_1_1  flow_out_1_8_1  1
    zhead_1_8_1_1  flow_in_1_8_1  1
    zhead_1_8_1_2  flow_out_1_8_1  1
    zhead_1_8_1_2  flow_in_1_8_2  1
    zhead_1_8_1_2  flow_cost_1_8  -0.5235987755982988
    zhead_1_8_1_3  flow_out_1_8_1  1
    zhead_1_8_1_3  flow_in_1_8_3  1
    zhead_1_8_1_3  flow_cost_1_8  -1.0471975511965979
    zhead_1_8_1_11  flow_out_1_8_1  1
    zhead_1_8_1_11  flow_in_1_8_11  1
    zhead_1_8_1_11  flow_cost_1_8  -1.0471975511965983
    zhead_1_8_2_0  flow_out_1_8_2  1
    zhead_1_8_2_0  flow_in_1_8_0  1
    zhead_1_8_2_0  flow_cost_1_8  -1.0471975511965974
    zhead_1_8_2_1  flow_out_1_8_2  1
    zhead_1_8_2_1  flow_in_1_8_1  1
    zhead_1_8_2_1  flow_cost_1_8  -0.5235987755982991
    zhead_1_8_2_2  flow_out_1_8_2  1
    zhead_1_8_2_2  flow_in_1_8_2  1
    zhead_1_8_2_3  flow_out_1_8_2  1
    zhead_1_8_2_3  flow_in_1_8_3  1
    zhead_1_8_2_3  flow_cost_1_8  -0.5235987755982989
    zhead_1_8_2_4  flow_out_1_8_2  1
    zhead_1_8_2_4  flow_in_1_8_4  1
    zhead_1_8_2_4  flow_cost_1_8  -1.0471975511965976
    zhead_1_8_3_1  flow_out_1_8_3  1
    zhead_1_8_3_1  flow_in_1_8_1  1
    zhead_1_8_3_1  flow_cost_1_8  -1.0471975511965983
    zhead_1_8_3_2  flow_out_1_8_3  1
    zhead_1_8_3_2  flow_in_1_8_2  1
    zhead_1_8_3_2  flow_cost_1_8  -0.5235987755982991
    zhead_1_8_3_3  flow_out_1_8_3  1
    zhead_1_8_3_3  flow_in_1_8_3  1
    zhead_1_8_3_4  flow_out_1_8_3  1
    zhead_1_8_3_4  flow_in_1_8_4  1
    zhead_1_8_3_4  flow_cost_1_8  -0.5235987755982987
    zhead_1_8_3_5  flow_out_1_8_3  1
    zhead_1_8_3_5  flow_in_1_8_5  1
    zhead_1_8_3_5  flow_cost_1_8  -1.0471975511965979
    zhead_1_8_4_2  flow_out_1_8_4  1
    zhead_1_8_4_2  flow_in_1_8_2  1
    zhead_1_8_4_2  flow_cost_1_8  -1.0471975511965974
    zhead_1_8_4_3  flow_out_1_8_4  1
    zhead_1_8_4_3  flow_in_1_8_3  1
    zhead_1_8_4_3  flow_cost_1_8  -0.5235987755982983
    zhead_1_8_4_4  flow_out_1_8_4  1
    zhead_1_8_4_4  flow_in_1_8_4  1
    zhead_1_8_4_5  flow_out_1_8_4  1
    zhead_1_8_4_5  flow_in_1_8_5  1
    zhead_1_8_4_5  flow_cost_1_8  -0.5235987755982991
    zhead_1_8_4_6  flow_out_1_8_4  1
    zhead_1_8_4_6  flow_in_1_8_6  1
    zhead_1_8_4_6  flow_cost_1_8  -1.0471975511965979
    zhead_1_8_5_3  flow_out_1_8_5  1
    zhead_1_8_5_3  flow_in_1_8_3  1
    zhead_1_8_5_3  flow_cost_1_8  -1.0471975511965983
    zhead_1_8_5_4  flow_out_1_8_5  1
    zhead_1_8_5_4  flow_in_1_8_4  1
    zhead_1_8_5_4  flow_cost_1_8  -0.5235987755982991
    zhead_1_8_5_5  flow_out_1_8_5  1
    zhead_1_8_5_5  flow_in_1_8_5  1
    zhead_1_8_5_6  flow_out_1_8_5  1
    zhead_1_8_5_6  flow_in_1_8_6  1
    zhead_1_8_5_6  flow_cost_1_8  -0.5235987755982987
    zhead_1_8_5_7  flow_out_1_8_5  1
    zhead_1_8_5_7  flow_in_1_8_7  1
    zhead_1_8_5_7  flow_cost_1_8  -1.0471975511965974
    zhead_1_8_6_4  flow_out_1_8_6  1
    zhead_1_8_6_4  flow_in_1_8_4  1
    zhead_1_8_6_4  flow_cost_1_8  -1.0471975511965983
    zhead_1_8_6_5  flow_out_1_8_6  1
    zhead_1_8_6_5  flow_in_1_8_5  1
    zhead_1_8_6_5  flow_cost_1_8  -0.5235987755982983
    zhead_1_8_6_6  flow_out_1_8_6  1
    zhead_1_8_6_6  flow_in_1_8_6  1
    zhead_1_8_6_7  flow_out_1_8_6  1
    zhead_1_8_6_7  flow_in_1_8_7  1
    zhead_1_8_6_7  flow_cost_1_8  -0.5235987755982987
    zhead_1_8_6_8  flow_out_1_8_6  1
    zhead_1_8_6_8  flow_in_1_8_8  1
    zhead_1_8_6_8  flow_cost_1_8  -1.0471975511965974
    zhead_1_8_7_5  flow_out_1_8_7  1
    zhead_1_8_7_5  flow_in_1_8_5  1
    zhead_1_8_7_5  flow_cost_1_8  -1.0471975511965974
    zhead_1_8_7_6  flow_out_1_8_7  1
    zhead_1_8_7_6  flow_in_1_8_6  1
    zhead_1_8_7_6  flow_cost_1_8  -0.5235987755982983
    zhead_1_8_7_7  flow_out_1_8_7  1
    zhead_1_8_7_7  flow_in_1_8_7  1
    zhead_1_8_7_8  flow_out_1_8_7  1
    zhead_1_8_7_8  flow_in_1_8_8  1
    zhead_1_8_7_8  flow_cost_1_8  -0.5235987755982987
    zhead_1_8_7_9  flow_out_1_8_7  1
    zhead_1_8_7_9  flow_in_1_8_9  1
    zhead_1_8_7_9  flow_cost_1_8  -1.0471975511965979
    zhead_1_8_8_6  flow_out_1_8_8  1
    zhead_1_8_8_6  flow_in_1_8_6  1
    zhead_1_8_8_6  flow_cost_1_8  -1.0471975511965974
    zhead_1_8_8_7  flow_out_1_8_8  1
    zhead_1_8_8_7  flow_in_1_8_7  1
    zhead_1_8_8_7  flow_cost_1_8  -0.5235987755982983
    zhead_1_8_8_8  flow_out_1_8_8  1
    zhead_1_8_8_8  flow_in_1_8_8  1
    zhead_1_8_8_9  flow_out_1_8_8  1
    zhead_1_8_8_9  flow_in_1_8_9  1
    zhead_1_8_8_9  flow_cost_1_8  -0.5235987755982991
    zhead_1_8_8_10  flow_out_1_8_8  1
    zhead_1_8_8_10  flow_in_1_8_10  1
    zhead_1_8_8_10  flow_cost_1_8  -1.0471975511965983
    zhead_1_8_9_7  flow_out_1_8_9  1
    zhead_1_8_9_7  flow_in_1_8_7  1
    zhead_1_8_9_7  flow_cost_1_8  -1.0471975511965983
    zhead_1_8_9_8  flow_out_1_8_9  1
    zhead_1_8_9_8  flow_in_1_8_8  1
    zhead_1_8_9_8  flow_cost_1_8  -0.5235987755982991
    zhead_1_8_9_9  flow_out_1_8_9  1
    zhead_1_8_9_9  flow_in_1_8_9  1
    zhead_1_8_9_10  flow_out_1_8_9  1
    zhead_1_8_9_10  flow_in_1_8_10  1
    zhead_1_8_9_10  flow_cost_1_8  -0.5235987755982991
    zhead_1_8_9_11  flow_out_1_8_9  1
    zhead_1_8_9_11  flow_in_1_8_11  1
    zhead_1_8_9_11  flow_cost_1_8  -1.0471975511965974
    zhead_1_8_10_0  flow_out_1_8_10  1
    zhead_1_8_10_0  flow_in_1_8_0  1
    zhead_1_8_10_0  flow_cost_1_8  -1.0471975511965974
    zhead_1_8_10_8  flow_out_1_8_10  1
    zhead_1_8_10_8  flow_in_1_8_8  1
    zhead_1_8_10_8  flow_cost_1_8  -1.0471975511965983
    zhead_1_8_10_9  flow_out_1_8_10  1
    zhead_1_8_10_9  flow_in_1_8_9  1
    zhead_1_8_10_9  flow_cost_1_8  -0.5235987755982991
    zhead_1_8_10_10  flow_out_1_8_10  1
    zhead_1_8_10_10  flow_in_1_8_10  1
    zhead_1_8_10_11  flow_out_1_8_10  1
    zhead_1_8_10_11  flow_in_1_8_11  1
    zhead_1_8_10_11  flow_cost_1_8  -0.5235987755982983
    zhead_1_8_11_0  flow_out_1_8_11  1
    zhead_1_8_11_0  flow_in_1_8_0  1
    zhead_1_8_11_0  flow_cost_1_8  -0.5235987755982991
    zhead_1_8_11_1  flow_out_1_8_11  1
    zhead_1_8_11_1  flow_in_1_8_1  1
    zhead_1_8_11_1  flow_cost_1_8  -1.0471975511965983
    zhead_1_8_11_9  flow_out_1_8_11  1
    zhead_1_8_11_9  flow_in_1_8_9  1
    zhead_1_8_11_9  flow_cost_1_8  -1.0471975511965974
    zhead_1_8_11_10  flow_out_1_8_11  1
    zhead_1_8_11_10  flow_in_1_8_10  1
    zhead_1_8_11_10  flow_cost_1_8  -0.5235987755982983
    zhead_1_8_11_11  flow_out_1_8_11  1
    zhead_1_8_11_11  flow_in_1_8_11  1
    dpsiabs_1_8  obj       0.1
    dpsiabs_1_8  flow_cost_1_8  1
    zhead_1_9_0_0  flow_out_1_9_0  1
    zhead_1_9_0_0  flow_in_1_9_0  1
    zhead_1_9_0_1  flow_out_1_9_0  1
    zhead_1_9_0_1  flow_in_1_9_1  1
    zhead_1_9_0_1  flow_cost_1_9  -0.5235987755982988
    zhead_1_9_0_2  flow_out_1_9_0  1
    zhead_1_9_0_2  flow_in_1_9_2  1
    zhead_1_9_0_2  flow_cost_1_9  -1.0471975511965976
    zhead_1_9_0_10  flow_out_1_9_0  1
    zhead_1_9_0_10  flow_in_1_9_10  1
    zhead_1_9_0_10  flow_cost_1_9  -1.0471975511965974
    zhead_1_9_0_11  flow_out_1_9_0  1
    zhead_1_9_0_11  flow_in_1_9_11  1
    zhead_1_9_0_11  flow_cost_1_9  -0.5235987755982991
    zhead_1_9_1_0  flow_out_1_9_1  1
    zhead_1_9_1_0  flow_in_1_9_0  1
    zhead_1_9_1_0  flow_cost_1_9  -0.5235987755982991
    zhead_1_9_1_1  flow_out_1_9_1  1
    zhead_1_9_1_1  flow_in_1_9_1  1
    zhead_1_9_1_2  flow_out_1_9_1  1
    zhead_1_9_1_2  flow_in_1_9_2  1
    zhead_1_9_1_2  flow_cost_1_9  -0.5235987755982988
    zhead_1_9_1_3  flow_out_1_9_1  1
    zhead_1_9_1_3  flow_in_1_9_3  1
    zhead_1_9_1_3  flow_cost_1_9  -1.0471975511965979
    zhead_1_9_1_11  flow_out_1_9_1  1
    zhead_1_9_1_11  flow_in_1_9_11  1
    zhead_1_9_1_11  flow_cost_1_9  -1.0471975511965983
    zhead_1_9_2_0  flow_out_1_9_2  1
    zhead_1_9_2_0  flow_in_1_9_0  1
    zhead_1_9_2_0  flow_cost_1_9  -1.0471975511965974
    zhead_1_9_2_1  flow_out_1_9_2  1
    zhead_1_9_2_1  flow_in_1_9_1  1
    zhead_1_9_2_1  flow_cost_1_9  -0.5235987755982991
    zhead_1_9_2_2  flow_out_1_9_2  1
    zhead_1_9_2_2  flow_in_1_9_2  1
    zhead_1_9_2_3  flow_out_1_9_2  1
    zhead_1_9_2_3  flow_in_1_9_3  1
    zhead_1_9_2_3  flow_cost_1_9  -0.5235987755982989
    zhead_1_9_2_4  flow_out_1_9_2  1
    zhead_1_9_2_4  flow_in_1_9_4  1
    zhead_1_9_2_4  flow_cost_1_9  -1.0471975511965976
    zhead_1_9_3_1  flow_out_1_9_3  1
    zhead_1_9_3_1  flow_in_1_9_1  1
    zhead_1_9_3_1  flow_cost_1_9  -1.0471975511965983
    zhead_1_9_3_2  flow_out_1_9_3  1
    zhead_1_9_3_2  flow_in_1_9_2  1
    zhead_1_9_3_2  flow_cost_1_9  -0.5235987755982991
    zhead_1_9_3_3  flow_out_1_9_3  1
    zhead_1_9_3_3  flow_in_1_9_3  1
    zhead_1_9_3_4  flow_out_1_9_3  1
    zhead_1_9_3_4  flow_in_1_9_4  1
    zhead_1_9_3_4  flow_cost_1_9  -0.5235987755982987
    zhead_1_9_3_5  flow_out_1_9_3  1
    zhead_1_9_3_5  flow_in_1_9_5  1
    zhead_1_9_3_5  flow_cost_1_9  -1.0471975511965979
    zhead_1_9_4_2  flow_out_1_9_4  1
    zhead_1_9_4_2  flow_in_1_9_2  1
    zhead_1_9_4_2  flow_cost_1_9  -1.0471975511965974
    zhead_1_9_4_3  flow_out_1_9_4  1
    zhead_1_9_4_3  flow_in_1_9_3  1
    zhead_1_9_4_3  flow_cost_1_9  -0.5235987755982983
    zhead_1_9_4_4  flow_out_1_9_4  1
    zhead_1_9_4_4  flow_in_1_9_4  1
    zhead_1_9_4_5  flow_out_1_9_4  1
    zhead_1_9_4_5  flow_in_1_9_5  1
    zhead_1_9_4_5  flow_cost_1_9  -0.5235987755982991
    zhead_1_9_4_6  flow_out_1_9_4  1
    zhead_1_9_4_6  flow_in_1_9_6  1
    zhead_1_9_4_6  flow_cost_1_9  -1.0471975511965979
    zhead_1_9_5_3  flow_out_1_9_5  1
    zhead_1_9_5_3  flow_in_1_9_3  1
    zhead_1_9_5_3  flow_cost_1_9  -1.0471975511965983
    zhead_1_9_5_4  flow_out_1_9_5  1
    zhead_1_9_5_4  flow_in_1_9_4  1
    zhead_1_9_5_4  flow_cost_1_9  -0.5235987755982991
    zhead_1_9_5_5  flow_out_1_9_5  1
    zhead_1_9_5_5  flow_in_1_9_5  1
    zhead_1_9_5_6  flow_out_1_9_5  1
    zhead_1_9_5_6  flow_in_1_9_6  1
    zhead_1_9_5_6  flow_cost_1_9  -0.5235987755982987
    zhead_1_9_5_7  flow_out_1_9_5  1
    zhead_1_9_5_7  flow_in_1_9_7  1
    zhead_1_9_5_7  flow_cost_1_9  -1.0471975511965974
    zhead_1_9_6_4  flow_out_1_9_6  1
    zhead_1_9_6_4  flow_in_1_9_4  1
    zhead_1_9_6_4  flow_cost_1_9  -1.0471975511965983
    zhead_1_9_6_5  flow_out_1_9_6  1
    zhead_1_9_6_5  flow_in_1_9_5  1
    zhead_1_9_6_5  flow_cost_1_9  -0.5235987755982983
    zhead_1_9_6_6  flow_out_1_9_6  1
    zhead_1_9_6_6  flow_in_1_9_6  1
    zhead_1_9_6_7  flow_out_1_9_6  1
    zhead_1_9_6_7  flow_in_1_9_7  1
    zhead_1_9_6_7  flow_cost_1_9  -0.5235987755982987
    zhead_1_9_6_8  flow_out_1_9_6  1
    zhead_1_9_6_8  flow_in_1_9_8  1
    zhead_1_9_6_8  flow_cost_1_9  -1.0471975511965974
    zhead_1_9_7_5  flow_out_1_9_7  1
    zhead_1_9_7_5  flow_in_1_9_5  1
    zhead_1_9_7_5  flow_cost_1_9  -1.0471975511965974
    zhead_1_9_7_6  flow_out_1_9_7  1
    zhead_1_9_7_6  flow_in_1_9_6  1
    zhead_1_9_7_6  flow_cost_1_9  -0.5235987755982983
    zhead_1_9_7_7  flow_out_1_9_7  1
    zhead_1_9_7_7  flow_in_1_9_7  1
    zhead_1_9_7_8  flow_out_1_9_7  1
    zhead_1_9_7_8  flow_in_1_9_8  1
    zhead_1_9_7_8  flow_cost_1_9  -0.5235987755982987
    zhead_1_9_7_9  flow_out_1_9_7  1
    zhead_1_9_7_9  flow_in_1_9_9  1
    zhead_1_9_7_9  flow_cost_1_9  -1.0471975511965979
    zhead_1_9_8_6  flow_out_1_9_8  1
    zhead_1_9_8_6  flow_in_1_9_6  1
    zhead_1_9_8_6  flow_cost_1_9  -1.0471975511965974
    zhead_1_9_8_7  flow_out_1_9_8  1
    zhead_1_9_8_7  flow_in_1_9_7  1
    zhead_1_9_8_7  flow_cost_1_9  -0.5235987755982983
    zhead_1_9_8_8  flow_out_1_9_8  1
    zhead_1_9_8_8  flow_in_1_9_8  1
    zhead_1_9_8_9  flow_out_1_9_8  1
    zhead_1_9_8_9  flow_in_1_9_9  1
    zhead_1_9_8_9  flow_cost_1_9  -0.5235987755982991
    zhead_1_9_8_10  flow_out_1_9_8  1
    zhead_1_9_8_10  flow_in_1_9_10  1
    zhead_1_9_8_10  flow_cost_1_9  -1.0471975511965983
    zhead_1_9_9_7  flow_out_1_9_9  1
    zhead_1_9_9_7  flow_in_1_9_7  1
    zhead_1_9_9_7  flow_cost_1_9  -1.0471975511965983
    zhead_1_9_9_8  flow_out_1_9_9  1
    zhead_1_9_9_8  flow_in_1_9_8  1
    zhead_1_9_9_8  flow_cost_1_9  -0.5235987755982991
    zhead_1_9_9_9  flow_out_1_9_9  1
    zhead_1_9_9_9  flow_in_1_9_9  1
    zhead_1_9_9_10  flow_out_1_9_9  1
    zhead_1_9_9_10  flow_in_1_9_10  1
    zhead_1_9_9_10  flow_cost_1_9  -0.5235987755982991
    zhead_1_9_9_11  flow_out_1_9_9  1
    zhead_1_9_9_11  flow_in_1_9_11  1
    zhead_1_9_9_11  flow_cost_1_9  -1.0471975511965974
    zhead_1_9_10_0  flow_out_1_9_10  1
    zhead_1_9_10_0  flow_in_1_9_0  1
    zhead_1_9_10_0  flow_cost_1_9  -1.0471975511965974
    zhead_1_9_10_8  flow_out_1_9_10  1
    zhead_1_9_10_8  flow_in_1_9_8  1
    zhead_1_9_10_8  flow_cost_1_9  -1.0471975511965983
    zhead_1_9_10_9  flow_out_1_9_10  1
    zhead_1_9_10_9  flow_in_1_9_9  1
    zhead_1_9_10_9  flow_cost_1_9  -0.5235987755982991
    zhead_1_9_10_10  flow_out_1_9_10  1
    zhead_1_9_10_10  flow_in_1_9_10  1
    zhead_1_9_10_11  flow_out_1_9_10  1
    zhead_1_9_10_11  flow_in_1_9_11  1
    zhead_1_9_10_11  flow_cost_1_9  -0.5235987755982983
    zhead_1_9_11_0  flow_out_1_9_11  1
    zhead_1_9_11_0  flow_in_1_9_0  1
    zhead_1_9_11_0  flow_cost_1_9  -0.5235987755982991
    zhead_1_9_11_1  flow_out_1_9_11  1
    zhead_1_9_11_1  flow_in_1_9_1  1
    zhead_1_9_11_1  flow_cost_1_9  -1.0471975511965983
    zhead_1_9_11_9  flow_out_1_9_11  1
    zhead_1_9_11_9  flow_in_1_9_9  1
    zhead_1_9_11_9  flow_cost_1_9  -1.0471975511965974
    zhead_1_9_11_10  flow_out_1_9_11  1
    zhead_1_9_11_10  flow_in_1_9_10  1
    zhead_1_9_11_10  flow_cost_1_9  -0.5235987755982983
    zhead_1_9_11_11  flow_out_1_9_11  1
    zhead_1_9_11_11  flow_in_1_9_11  1
    dpsiabs_1_9  obj       0.1
    dpsiabs_1_9  flow_cost_1_9  1
    zhead_1_10_0_0  flow_out_1_10_0  1
    zhead_1_10_0_0  flow_in_1_10_0  1
    zhead_1_10_0_1  flow_out_1_10_0  1
    zhead_1_10_0_1  flow_in_1_10_1  1
    zhead_1_10_0_1  flow_cost_1_10  -0.5235987755982988
    zhead_1_10_0_2  flow_out_1_10_0  1
    zhead_1_10_0_2  flow_in_1_10_2  1
    zhead_1_10_0_2  flow_cost_1_10  -1.0471975511965976
    zhead_1_10_0_10  flow_out_1_10_0  1
    zhead_1_10_0_10  flow_in_1_10_10  1
    zhead_1_10_0_10  flow_cost_1_10  -1.0471975511965974
    zhead_1_10_0_11  flow_out_1_10_0  1
    zhead_1_10_0_11  flow_in_1_10_11  1
    zhead_1_10_0_11  flow_cost_1_10  -0.5235987755982991
    zhead_1_10_1_0  flow_out_1_10_1  1
    zhead_1_10_1_0  flow_in_1_10_0  1
    zhead_1_10_1_0  flow_cost_1_10  -0.5235987755982991
    zhead_1_10_1_1  flow_out_1_10_1  1
    zhead_1_10_1_1  flow_in_1_10_1  1
    zhead_1_10_1_2  flow_out_1_10_1  1
    zhead_1_10_1_2  flow_in_1_10_2  1
    zhead_1_10_1_2  flow_cost_1_10  -0.5235987755982988
    zhead_1_10_1_3  flow_out_1_10_1  1
    zhead_1_10_1_3  flow_in_1_10_3  1
    zhead_1_10_1_3  flow_cost_1_10  -1.0471975511965979
    zhead_1_10_1_11  flow_out_1_10_1  1
    zhead_1_10_1_11  flow_in_1_10_11  1
    zhead_1_10_1_11  flow_cost_1_10  -1.0471975511965983
    zhead_1_10_2_0  flow_out_1_10_2  1
    zhead_1_10_2_0  flow_in_1_10_0  1
    zhead_1_10_2_0  flow_cost_1_10  -1.0471975511965974
    zhead_1_10_2_1  flow_out_1_10_2  1
    zhead_1_10_2_1  flow_in_1_10_1  1
    zhead_1_10_2_1  flow_cost_1_10  -0.5235987755982991
    zhead_1_10_2_2  flow_out_1_10_2  1
    zhead_1_10_2_2  flow_in_1_10_2  1
    zhead_1_10_2_3  flow_out_1_10_2  1
    zhead_1_10_2_3  flow_in_1_10_3  1
    zhead_1_10_2_3  flow_cost_1_10  -0.5235987755982989
    zhead_1_10_2_4  flow_out_1_10_2  1
    zhead_1_10_2_4  flow_in_1_10_4  1
    zhead_1_10_2_4  flow_cost_1_10  -1.0471975511965976
    zhead_1_10_3_1  flow_out_1_10_3  1
    zhead_1_10_3_1  flow_in_1_10_1  1
    zhead_1_10_3_1  flow_cost_1_10  -1.0471975511965983
    zhead_1_10_3_2  flow_out_1_10_3  1
    zhead_1_10_3_2  flow_in_1_10_2  1
    zhead_1_10_3_2  flow_cost_1_10  -0.5235987755982991
    zhead_1_10_3_3  flow_out_1_10_3  1
    zhead_1_10_3_3  flow_in_1_10_3  1
    zhead_1_10_3_4  flow_out_1_10_3  1
    zhead_1_10_3_4  flow_in_1_10_4  1
    zhead_1_10_3_4  flow_cost_1_10  -0.5235987755982987
    zhead_1_10_3_5  flow_out_1_10_3  1
    zhead_1_10_3_5  flow_in_1_10_5  1
    zhead_1_10_3_5  flow_cost_1_10  -1.0471975511965979
    zhead_1_10_4_2  flow_out_1_10_4  1
    zhead_1_10_4_2  flow_in_1_10_2  1
    zhead_1_10_4_2  flow_cost_1_10  -1.0471975511965974
    zhead_1_10_4_3  flow_out_1_10_4  1
    zhead_1_10_4_3  flow_in_1_10_3  1
    zhead_1_10_4_3  flow_cost_1_10  -0.5235987755982983
    zhead_1_10_4_4  flow_out_1_10_4  1
    zhead_1_10_4_4  flow_in_1_10_4  1
    zhead_1_10_4_5  flow_out_1_10_4  1
    zhead_1_10_4_5  flow_in_1_10_5  1
    zhead_1_10_4_5  flow_cost_1_10  -0.5235987755982991
    zhead_1_10_4_6  flow_out_1_10_4  1
    zhead_1_10_4_6  flow_in_1_10_6  1
    zhead_1_10_4_6  flow_cost_1_10  -1.0471975511965979
    zhead_1_10_5_3  flow_out_1_10_5  1
    zhead_1_10_5_3  flow_in_1_10_3  1
    zhead_1_10_5_3  flow_cost_1_10  -1.0471975511965983
    zhead_1_10_5_4  flow_out_1_10_5  1
    zhead_1_10_5_4  flow_in_1_10_4  1
    zhead_1_10_5_4  flow_cost_1_10  -0.5235987755982991
    zhead_1_10_5_5  flow_out_1_10_5  1
    zhead_1_10_5_5  flow_in_1_10_5  1
    zhead_1_10_5_6  flow_out_1_10_5  1
    zhead_1_10_5_6  flow_in_1_10_6  1
    zhead_1_10_5_6  flow_cost_1_10  -0.5235987755982987
    zhead_1_10_5_7  flow_out_1_10_5  1
    zhead_1_10_5_7  flow_in_1_10_7  1
    zhead_1_10_5_7  flow_cost_1_10  -1.0471975511965974
    zhead_1_10_6_4  flow_out_1_10_6  1
    zhead_1_10_6_4  flow_in_1_10_4  1
    zhead_1_10_6_4  flow_cost_1_10  -1.0471975511965983
    zhead_1_10_6_5  flow_out_1_10_6  1
    zhead_1_10_6_5  flow_in_1_10_5  1
    zhead_1_10_6_5  flow_cost_1_10  -0.5235987755982983
    zhead_1_10_6_6  flow_out_1_10_6  1
    zhead_1_10_6_6  flow_in_1_10_6  1
    zhead_1_10_6_7  flow_out_1_10_6  1
    zhead_1_10_6_7  flow_in_1_10_7  1
    zhead_1_10_6_7  flow_cost_1_10  -0.5235987755982987
    zhead_1_10_6_8  flow_out_1_10_6  1
    zhead_1_10_6_8  flow_in_1_10_8  1
    zhead_1_10_6_8  flow_cost_1_10  -1.0471975511965974
    zhead_1_10_7_5  flow_out_1_10_7  1
    zhead_1_10_7_5  flow_in_1_10_5  1
    zhead_1_10_7_5  flow_cost_1_10  -1.0471975511965974
    zhead_1_10_7_6  flow_out_1_10_7  1
    zhead_1_10_7_6  flow_in_1_10_6  1
    zhead_1_10_7_6  flow_cost_1_10  -0.5235987755982983
    zhead_1_10_7_7  flow_out_1_10_7  1
    zhead_1_10_7_7  flow_in_1_10_7  1
    zhead_1_10_7_8  flow_out_1_10_7  1
    zhead_1_10_7_8  flow_in_1_10_8  1
    zhead_1_10_7_8  flow_cost_1_10  -0.5235987755982987
    zhead_1_10_7_9  flow_out_1_10_7  1
    zhead_1_10_7_9  flow_in_1_10_9  1
    zhead_1_10_7_9  flow_cost_1_10  -1.0471975511965979
    zhead_1_10_8_6  flow_out_1_10_8  1
    zhead_1_10_8_6  flow_in_1_10_6  1
    zhead_1_10_8_6  flow_cost_1_10  -1.0471975511965974
    zhead_1_10_8_7  flow_out_1_10_8  1
    zhead_1_10_8_7  flow_in_1_10_7  1
    zhead_1_10_8_7  flow_cost_1_10  -0.5235987755982983
    zhead_1_10_8_8  flow_out_1_10_8  1
    zhead_1_10_8_8  flow_in_1_10_8  1
    zhead_1_10_8_9  flow_out_1_10_8  1
    zhead_1_10_8_9  flow_in_1_10_9  1
    zhead_1_10_8_9  flow_cost_1_10  -0.5235987755982991
    zhead_1_10_8_10  flow_out_1_10_8  1
    zhead_1_10_8_10  flow_in_1_10_10  1
    zhead_1_10_8_10  flow_cost_1_10  -1.0471975511965983
    zhead_1_10_9_7  flow_out_1_10_9  1
    zhead_1_10_9_7  flow_in_1_10_7  1
    zhead_1_10_9_7  flow_cost_1_10  -1.0471975511965983
    zhead_1_10_9_8  flow_out_1_10_9  1
    zhead_1_10_9_8  flow_in_1_10_8  1
    zhead_1_10_9_8  flow_cost_1_10  -0.5235987755982991
    zhead_1_10_9_9  flow_out_1_10_9  1
    zhead_1_10_9_9  flow_in_1_10_9  1
    zhead_1_10_9_10  flow_out_1_10_9  1
    zhead_1_10_9_10  flow_in_1_10_10  1
    zhead_1_10_9_10  flow_cost_1_10  -0.5235987755982991
    zhead_1_10_9_11  flow_out_1_10_9  1
    zhead_1_10_9_11  flow_in_1_10_11  1
    zhead_1_10_9_11  flow_cost_1_10  -1.0471975511965974
    zhead_1_10_10_0  flow_out_1_10_10  1
    zhead_1_10_10_0  flow_in_1_10_0  1
    zhead_1_10_10_0  flow_cost_1_10  -1.0471975511965974
    zhead_1_10_10_8  flow_out_1_10_10  1
    zhead_1_10_10_8  flow_in_1_10_8  1
    zhead_1_10_10_8  flow_cost_1_10  -1.0471975511965983
    zhead_1_10_10_9  flow_out_1_10_10  1
    zhead_1_10_10_9  flow_in_1_10_9  1
    zhead_1_10_10_9  flow_cost_1_10  -0.5235987755982991
    zhead_1_10_10_10  flow_out_1_10_10  1
    zhead_1_10_10_10  flow_in_1_10_10  1
    zhead_1_10_10_11  flow_out_1_10_10  1
    zhead_1_10_10_11  flow_in_1_10_11  1
    zhead_1_10_10_11  flow_cost_1_10  -0.5235987755982983
    zhead_1_10_11_0  flow_out_1_10_11  1
    zhead_1_10_11_0  flow_in_1_10_0  1
    zhead_1_10_11_0  flow_cost_1_10  -0.5235987755982991
    zhead_1_10_11_1  flow_out_1_10_11  1
    zhead_1_10_11_1  flow_in_1_10_1  1
    zhead_1_10_11_1  flow_cost_1_10  -1.0471975511965983
    zhead_1_10_11_9  flow_out_1_10_11  1
    zhead_1_10_11_9  flow_in_1_10_9  1
    zhead_1_10_11_9  flow_cost_1_10  -1.0471975511965974
    zhead_1_10_11_10  flow_out_1_10_11  1
    zhead_1_10_11_10  flow_in_1_10_10  1
    zhead_1_10_11_10  flow_cost_1_10  -0.5235987755982983
    zhead_1_10_11_11  flow_out_1_10_11  1
    zhead_1_10_11_11  flow_in_1_10_11  1
    dpsiabs_1_10  obj       0.1
    dpsiabs_1_10  flow_cost_1_10  1
    zhead_1_11_0_0  flow_out_1_11_0  1
    zhead_1_11_0_0  flow_in_1_11_0  1
    zhead_1_11_0_1  flow_out_1_11_0  1
    zhead_1_11_0_1  flow_in_1_11_1  1
    zhead_1_11_0_1  flow_cost_1_11  -0.5235987755982988
    zhead_1_11_0_2  flow_out_1_11_0  1
    zhead_1_11_0_2  flow_in_1_11_2  1
    zhead_1_11_0_2  flow_cost_1_11  -1.0471975511965976
    zhead_1_11_0_10  flow_out_1_11_0  1
    zhead_1_11_0_10  flow_in_1_11_10  1
    zhead_1_11_0_10  flow_cost_1_11  -1.0471975511965974
    zhead_1_11_0_11  flow_out_1_11_0  1
    zhead_1_11_0_11  flow_in_1_11_11  1
    zhead_1_11_0_11  flow_cost_1_11  -0.5235987755982991
    zhead_1_11_1_0  flow_out_1_11_1  1
    zhead_1_11_1_0  flow_in_1_11_0  1
    zhead_1_11_1_0  flow_cost_1_11  -0.5235987755982991
    zhead_1_11_1_1  flow_out_1_11_1  1
    zhead_1_11_1_1  flow_in_1_11_1  1
    zhead_1_11_1_2  flow_out_1_11_1  1
    zhead_1_11_1_2  flow_in_1_11_2  1
    zhead_1_11_1_2  flow_cost_1_11  -0.5235987755982988
    zhead_1_11_1_3  flow_out_1_11_1  1
    zhead_1_11_1_3  flow_in_1_11_3  1
    zhead_1_11_1_3  flow_cost_1_11  -1.0471975511965979
    zhead_1_11_1_11  flow_out_1_11_1  1
    zhead_1_11_1_11  flow_in_1_11_11  1
    zhead_1_11_1_11  flow_cost_1_11  -1.0471975511965983
    zhead_1_11_2_0  flow_out_1_11_2  1
    zhead_1_11_2_0  flow_in_1_11_0  1
    zhead_1_11_2_0  flow_cost_1_11  -1.0471975511965974
    zhead_1_11_2_1  flow_out_1_11_2  1
    zhead_1_11_2_1  flow_in_1_11_1  1
    zhead_1_11_2_1  flow_cost_1_11  -0.5235987755982991
    zhead_1_11_2_2  flow_out_1_11_2  1
    zhead_1_11_2_2  flow_in_1_11_2  1
    zhead_1_11_2_3  flow_out_1_11_2  1
    zhead_1_11_2_3  flow_in_1_11_3  1
    zhead_1_11_2_3  flow_cost_1_11  -0.5235987755982989
    zhead_1_11_2_4  flow_out_1_11_2  1
    zhead_1_11_2_4  flow_in_1_11_4  1
    zhead_1_11_2_4  flow_cost_1_11  -1.0471975511965976
    zhead_1_11_3_1  flow_out_1_11_3  1
    zhead_1_11_3_1  flow_in_1_11_1  1
    zhead_1_11_3_1  flow_cost_1_11  -1.0471975511965983
    zhead_1_11_3_2  flow_out_1_11_3  1
    zhead_1_11_3_2  flow_in_1_11_2  1
    zhead_1_11_3_2  flow_cost_1_11  -0.5235987755982991
    zhead_1_11_3_3  flow_out_1_11_3  1
    zhead_1_11_3_3  flow_in_1_11_3  1
    zhead_1_11_3_4  flow_out_1_11_3  1
    zhead_1_11_3_4  flow_in_1_11_4  1
    zhead_1_11_3_4  flow_cost_1_11  -0.5235987755982987
    zhead_1_11_3_5  flow_out_1_11_3  1
    zhead_1_11_3_5  flow_in_1_11_5  1
    zhead_1_11_3_5  flow_cost_1_11  -1.0471975511965979
    zhead_1_11_4_2  flow_out_1_11_4  1
    zhead_1_11_4_2  flow_in_1_11_2  1
    zhead_1_11_4_2  flow_cost_1_11  -1.0471975511965974
    zhead_1_11_4_3  flow_out_1_11_4  1
    zhead_1_11_4_3  flow_in_1_11_3  1
    zhead_1_11_4_3  flow_cost_1_11  -0.5235987755982983
    zhead_1_11_4_4  flow_out_1_11_4  1
    zhead_1_11_4_4  flow_in_1_11_4  1
    zhead_1_11_4_5  flow_out_1_11_4  1
    zhead_1_11_4_5  flow_in_1_11_5  1
    zhead_1_11_4_5  flow_cost_1_11  -0.5235987755982991
    zhead_1_11_4_6  flow_out_1_11_4  1
    zhead_1_11_4_6  flow_in_1_11_6  1
    zhead_1_11_4_6  flow_cost_1_11  -1.0471975511965979
    zhead_1_11_5_3  flow_out_1_11_5  1
    zhead_1_11_5_3  flow_in_1_11_3  1
    zhead_1_11_5_3  flow_cost_1_11  -1.0471975511965983
    zhead_1_11_5_4  flow_out_1_11_5  1
    zhead_1_11_5_4  flow_in_1_11_4  1
    zhead_1_11_5_4  flow_cost_1_11  -0.5235987755982991
    zhead_1_11_5_5  flow_out_1_11_5  1
    zhead_1_11_5_5  flow_in_1_11_5  1
    zhead_1_11_5_6  flow_out_1_11_5  1
    zhead_1_11_5_6  flow_in_1_11_6  1
    zhead_1_11_5_6  flow_cost_1_11  -0.5235987755982987
    zhead_1_11_5_7  flow_out_1_11_5  1
    zhead_1_11_5_7  flow_in_1_11_7  1
    zhead_1_11_5_7  flow_cost_1_11  -1.0471975511965974
    zhead_1_11_6_4  flow_out_1_11_6  1
    zhead_1_11_6_4  flow_in_1_11_4  1
    zhead_1_11_6_4  flow_cost_1_11  -1.0471975511965983
    zhead_1_11_6_5  flow_out_1_11_6  1
    zhead_1_11_6_5  flow_in_1_11_5  1
    zhead_1_11_6_5  flow_cost_1_11  -0.5235987755982983
    zhead_1_11_6_6  flow_out_1_11_6  1
    zhead_1_11_6_6  flow_in_1_11_6  1
    zhead_1_11_6_7  flow_out_1_11_6  1
    zhead_1_11_6_7  flow_in_1_11_7  1
    zhead_1_11_6_7  flow_cost_1_11  -0.5235987755982987
    zhead_1_11_6_8  flow_out_1_11_6  1
    zhead_1_11_6_8  flow_in_1_11_8  1
    zhead_1_11_6_8  flow_cost_1_11  -1.0471975511965974
    zhead_1_11_7_5  flow_out_1_11_7  1
    zhead_1_11_7_5  flow_in_1_11_5  1
    zhead_1_11_7_5  flow_cost_1_11  -1.0471975511965974
    zhead_1_11_7_6  flow_out_1_11_7  1
    zhead_1_11_7_6  flow_in_1_11_6  1
    zhead_1_11_7_6  flow_cost_1_11  -0.5235987755982983
    zhead_1_11_7_7  flow_out_1_11_7  1
    zhead_1_11_7_7  flow_in_1_11_7  1
    zhead_1_11_7_8  flow_out_1_11_7  1
    zhead_1_11_7_8  flow_in_1_11_8  1
    zhead_1_11_7_8  flow_cost_1_11  -0.5235987755982987
    zhead_1_11_7_9  flow_out_1_11_7  1
    zhead_1_11_7_9  flow_in_1_11_9  1
    zhead_1_11_7_9  flow_cost_1_11  -1.0471975511965979
    zhead_1_11_8_6  flow_out_1_11_8  1
    zhead_1_11_8_6  flow_in_1_11_6  1
    zhead_1_11_8_6  flow_cost_1_11  -1.0471975511965974
    zhead_1_11_8_7  flow_out_1_11_8  1
    zhead_1_11_8_7  flow_in_1_11_7  1
    zhead_1_11_8_7  flow_cost_1_11  -0.5235987755982983
    zhead_1_11_8_8  flow_out_1_11_8  1
    zhead_1_11_8_8  flow_in_1_11_8  1
    zhead_1_11_8_9  flow_out_1_11_8  1
    zhead_1_11_8_9  flow_in_1_11_9  1
    zhead_1_11_8_9  flow_cost_1_11  -0.5235987755982991
    zhead_1_11_8_10  flow_out_1_11_8  1
    zhead_1_11_8_10  flow_in_1_11_10  1
    zhead_1_11_8_10  flow_cost_1_11  -1.0471975511965983
    zhead_1_11_9_7  flow_out_1_11_9  1
    zhead_1_11_9_7  flow_in_1_11_7  1
    zhead_1_11_9_7  flow_cost_1_11  -1.0471975511965983
    zhead_1_11_9_8  flow_out_1_11_9  1
    zhead_1_11_9_8  flow_in_1_11_8  1
    zhead_1_11_9_8  flow_cost_1_11  -0.5235987755982991
    zhead_1_11_9_9  flow_out_1_11_9  1
    zhead_1_11_9_9  flow_in_1_11_9  1
    zhead_1_11_9_10  flow_out_1_11_9  1
    zhead_1_11_9_10  flow_in_1_11_10  1
    zhead_1_11_9_10  flow_cost_1_11  -0.5235987755982991
    zhead_1_11_9_11  flow_out_1_11_9  1
    zhead_1_11_9_11  flow_in_1_11_11  1
    zhead_1_11_9_11  flow_cost_1_11  -1.0471975511965974
    zhead_1_11_10_0  flow_out_1_11_10  1
    zhead_1_11_10_0  flow_in_1_11_0  1
    zhead_1_11_10_0  flow_cost_1_11  -1.0471975511965974
    zhead_1_11_10_8  flow_out_1_11_10  1
    zhead_1_11_10_8  flow_in_1_11_8  1
    zhead_1_11_10_8  flow_cost_1_11  -1.0471975511965983
    zhead_1_11_10_9  flow_out_1_11_10  1
    zhead_1_11_10_9  flow_in_1_11_9  1
    zhead_1_11_10_9  flow_cost_1_11  -0.5235987755982991
    zhead_1_11_10_10  flow_out_1_11_10  1
    zhead_1_11_10_10  flow_in_1_11_10  1
    zhead_1_11_10_11  flow_out_1_11_10  1
    zhead_1_11_10_11  flow_in_1_11_11  1
    zhead_1_11_10_11  flow_cost_1_11  -0.5235987755982983
    zhead_1_11_11_0  flow_out_1_11_11  1
    zhead_1_11_11_0  flow_in_1_11_0  1
    zhead_1_11_11_0  flow_cost_1_11  -0.5235987755982991
    zhead_1_11_11_1  flow_out_1_11_11  1
    zhead_1_11_11_1  flow_in_1_11_1  1
    zhead_1_11_11_1  flow_cost_1_11  -1.0471975511965983
    zhead_1_11_11_9  flow_out_1_11_11  1
    zhead_1_11_11_9  flow_in_1_11_9  1
    zhead_1_11_11_9  flow_cost_1_11  -1.0471975511965974
    zhead_1_11_11_10  flow_out_1_11_11  1
    zhead_1_11_11_10  flow_in_1_11_10  1
    zhead_1_11_11_10  flow_cost_1_11  -0.5235987755982983
    zhead_1_11_11_11  flow_out_1_11_11  1
    zhead_1_11_11_11  flow_in_1_11_11  1
    dpsiabs_1_11  obj       0.1
    dpsiabs_1_11  flow_cost_1_11  1
    MARKER0004  'MARKER'  'INTORG'
    bcon_0_1_0  indeg_1_0  1
    bcon_0_1_0  outdeg_0_0  1
    bcon_0_1_1  indeg_1_1  1
    bcon_0_1_1  outdeg_0_1  1
    bcon_0_1_1  cone_0_1_1_0_0  2.962436070859128
    bcon_0_1_1  cone_0_1_1_0_5  1.8539235540150463
    bcon_0_1_1  cone_0_1_1_1_0  2.1910000000000003
    bcon_0_1_1  cone_0_1_1_1_5  2.3590386112375716
    bcon_0_1_1  cone_0_1_1_2_0  2.722436070859129
    bcon_0_1_1  cone_0_1_1_2_5  2.291
    bcon_0_1_1  cone_0_1_1_3_0  2.5833464174210414
    bcon_0_1_1  cone_0_1_1_3_5  2.999038611237573
    bcon_0_1_1  cone_0_1_1_4_0  1.8109999999999997
    bcon_0_1_1  cone_0_1_1_4_5  2.9624360708591295
    bcon_0_1_1  cone_0_1_1_5_0  1.9433464174210413
    bcon_0_1_1  cone_0_1_1_5_5  2.1910000000000003
    bcon_0_1_1  cone_0_1_1_6_0  1.613923554015046
    bcon_0_1_1  cone_0_1_1_6_4  0.11157794517579989
    bcon_0_1_1  cone_0_1_1_6_5  2.722436070859129
    bcon_0_1_1  cone_0_1_1_7_0  0.9109999999999998
    bcon_0_1_1  cone_0_1_1_7_2  0.11157794517579811
    bcon_0_1_1  cone_0_1_1_7_3  0.28685793247266744
    bcon_0_1_1  cone_0_1_1_7_4  0.2683987413444151
    bcon_0_1_1  cone_0_1_1_7_5  2.5833464174210423
    bcon_0_1_1  cone_0_1_1_8_0  1.8539235540150463
    bcon_0_1_1  cone_0_1_1_8_1  0.286857932472667
    bcon_0_1_1  cone_0_1_1_8_2  0.26839874134441466
    bcon_0_1_1  cone_0_1_1_8_3  0.05745833516118015
    bcon_0_1_1  cone_0_1_1_8_5  1.8109999999999997
    bcon_0_1_1  cone_0_1_1_9_0  2.3590386112375725
    bcon_0_1_1  cone_0_1_1_9_1  0.05745833516118015
    bcon_0_1_1  cone_0_1_1_9_5  1.9433464174210417
    bcon_0_1_1  cone_0_1_1_10_0  2.2910000000000004
    bcon_0_1_1  cone_0_1_1_10_5  1.6139235540150476
    bcon_0_1_1  cone_0_1_1_11_0  2.999038611237572
    bcon_0_1_1  cone_0_1_1_11_5  0.9109999999999998
    bcon_0_1_2  indeg_1_2  1
    bcon_0_1_2  outdeg_0_2  1
    bcon_0_1_2  cone_0_1_2_0_0  2.962436070859128
    bcon_0_1_2  cone_0_1_2_0_5  1.8539235540150463
    bcon_0_1_2  cone_0_1_2_1_0  2.1910000000000003
    bcon_0_1_2  cone_0_1_2_1_5  2.3590386112375716
    bcon_0_1_2  cone_0_1_2_2_0  2.722436070859129
    bcon_0_1_2  cone_0_1_2_2_5  2.291
    bcon_0_1_2  cone_0_1_2_3_0  2.5833464174210414
    bcon_0_1_2  cone_0_1_2_3_5  2.999038611237573
    bcon_0_1_2  cone_0_1_2_4_0  1.8109999999999997
    bcon_0_1_2  cone_0_1_2_4_5  2.9624360708591295
    bcon_0_1_2  cone_0_1_2_5_0  1.9433464174210413
    bcon_0_1_2  cone_0_1_2_5_5  2.1910000000000003
    bcon_0_1_2  cone_0_1_2_6_0  1.613923554015046
    bcon_0_1_2  cone_0_1_2_6_4  0.11157794517579989
    bcon_0_1_2  cone_0_1_2_6_5  2.722436070859129
    bcon_0_1_2  cone_0_1_2_7_0  0.9109999999999998
    bcon_0_1_2  cone_0_1_2_7_2  0.11157794517579811
    bcon_0_1_2  cone_0_1_2_7_3  0.28685793247266744
    bcon_0_1_2  cone_0_1_2_7_4  0.2683987413444151
    bcon_0_1_2  cone_0_1_2_7_5  2.5833464174210423
    bcon_0_1_2  cone_0_1_2_8_0  1.8539235540150463
    bcon_0_1_2  cone_0_1_2_8_1  0.286857932472667
    bcon_0_1_2  cone_0_1_2_8_2  0.26839874134441466
    bcon_0_1_2  cone_0_1_2_8_3  0.05745833516118015
    bcon_0_1_2  cone_0_1_2_8_5  1.8109999999999997
    bcon_0_1_2  cone_0_1_2_9_0  2.3590386112375725
    bcon_0_1_2  cone_0_1_2_9_1  0.05745833516118015
    bcon_0_1_2  cone_0_1_2_9_5  1.9433464174210417
    bcon_0_1_2  cone_0_1_2_10_0  2.2910000000000004
    bcon_0_1_2  cone_0_1_2_10_5  1.6139235540150476
    bcon_0_1_2  cone_0_1_2_11_0  2.999038611237572
    bcon_0_1_2  cone_0_1_2_11_5  0.9109999999999998
    bcon_0_1_3  indeg_1_3  1
    bcon_0_1_3  outdeg_0_3  1
    bcon_0_1_3  cone_0_1_3_0_0  2.962436070859128
    bcon_0_1_3  cone_0_1_3_0_5  1.8539235540150463
    bcon_0_1_3  cone_0_1_3_1_0  2.1910000000000003
    bcon_0_1_3  cone_0_1_3_1_5  2.3590386112375716
    bcon_0_1_3  cone_0_1_3_2_0  2.722436070859129
    bcon_0_1_3  cone_0_1_3_2_5  2.291
    bcon_0_1_3  cone_0_1_3_3_0  2.5833464174210414
    bcon_0_1_3  cone_0_1_3_3_5  2.999038611237573
    bcon_0_1_3  cone_0_1_3_4_0  1.8109999999999997
    bcon_0_1_3  cone_0_1_3_4_5  2.9624360708591295
    bcon_0_1_3  cone_0_1_3_5_0  1.9433464174210413
    bcon_0_1_3  cone_0_1_3_5_5  2.1910000000000003
    bcon_0_1_3  cone_0_1_3_6_0  1.613923554015046
    bcon_0_1_3  cone_0_1_3_6_4  0.11157794517579989
    bcon_0_1_3  cone_0_1_3_6_5  2.722436070859129
    bcon_0_1_3  cone_0_1_3_7_0  0.9109999999999998
    bcon_0_1_3  cone_0_1_3_7_2  0.11157794517579811
    bcon_0_1_3  cone_0_1_3_7_3  0.28685793247266744
    bcon_0_1_3  cone_0_1_3_7_4  0.2683987413444151
    bcon_0_1_3  cone_0_1_3_7_5  2.5833464174210423
    bcon_0_1_3  cone_0_1_3_8_0  1.8539235540150463
    bcon_0_1_3  cone_0_1_3_8_1  0.286857932472667
    bcon_0_1_3  cone_0_1_3_8_2  0.26839874134441466
    bcon_0_1_3  cone_0_1_3_8_3  0.05745833516118015
    bcon_0_1_3  cone_0_1_3_8_5  1.8109999999999997
    bcon_0_1_3  cone_0_1_3_9_0  2.3590386112375725
    bcon_0_1_3  cone_0_1_3_9_1  0.05745833516118015
    bcon_0_1_3  cone_0_1_3_9_5  1.9433464174210417
    bcon_0_1_3  cone_0_1_3_10_0  2.2910000000000004
    bcon_0_1_3  cone_0_1_3_10_5  1.6139235540150476
    bcon_0_1_3  cone_0_1_3_11_0  2.999038611237572
    bcon_0_1_3  cone_0_1_3_11_5  0.9109999999999998
    bcon_0_1_4  indeg_1_4  1
    bcon_0_1_4  outdeg_0_4  1
    bcon_0_1_4  cone_0_1_4_0_0  2.962436070859128
    bcon_0_1_4  cone_0_1_4_0_5  1.8539235540150463
    bcon_0_1_4  cone_0_1_4_1_0  2.1910000000000003
    bcon_0_1_4  cone_0_1_4_1_5  2.3590386112375716
    bcon_0_1_4  cone_0_1_4_2_0  2.722436070859129
    bcon_0_1_4  cone_0_1_4_2_5  2.291
    bcon_0_1_4  cone_0_1_4_3_0  2.5833464174210414
    bcon_0_1_4  cone_0_1_4_3_5  2.999038611237573
    bcon_0_1_4  cone_0_1_4_4_0  1.8109999999999997
    bcon_0_1_4  cone_0_1_4_4_5  2.9624360708591295
    bcon_0_1_4  cone_0_1_4_5_0  1.9433464174210413
    bcon_0_1_4  cone_0_1_4_5_5  2.1910000000000003
    bcon_0_1_4  cone_0_1_4_6_0  1.613923554015046
    bcon_0_1_4  cone_0_1_4_6_4  0.11157794517579989
    bcon_0_1_4  cone_0_1_4_6_5  2.722436070859129
    bcon_0_1_4  cone_0_1_4_7_0  0.9109999999999998
    bcon_0_1_4  cone_0_1_4_7_2  0.11157794517579811
    bcon_0_1_4  cone_0_1_4_7_3  0.28685793247266744
    bcon_0_1_4  cone_0_1_4_7_4  0.2683987413444151
    bcon_0_1_4  cone_0_1_4_7_5  2.5833464174210423
    bcon_0_1_4  cone_0_1_4_8_0  1.8539235540150463
    bcon_0_1_4  cone_0_1_4_8_1  0.286857932472667
    bcon_0_1_4  cone_0_1_4_8_2  0.26839874134441466
    bcon_0_1_4  cone_0_1_4_8_3  0.05745833516118015
    bcon_0_1_4  cone_0_1_4_8_5  1.8109999999999997
    bcon_0_1_4  cone_0_1_4_9_0  2.3590386112375725
    bcon_0_1_4  cone_0_1_4_9_1  0.05745833516118015
    bcon_0_1_4  cone_0_1_4_9_5  1.9433464174210417
    bcon_0_1_4  cone_0_1_4_10_0  2.2910000000000004
    bcon_0_1_4  cone_0_1_4_10_5  1.6139235540150476
    bcon_0_1_4  cone_0_1_4_11_0  2.999038611237572
    bcon_0_1_4  cone_0_1_4_11_5  0.9109999999999998
    bcon_0_1_5  indeg_1_5  1
    bcon_0_1_5  outdeg_0_5  1
    bcon_0_1_5  cone_0_1_5_0_0  2.962436070859128
    bcon_0_1_5  cone_0_1_5_0_5  1.8539235540150463
    bcon_0_1_5  cone_0_1_5_1_0  2.1910000000000003
    bcon_0_1_5  cone_0_1_5_1_5  2.3590386112375716
    bcon_0_1_5  cone_0_1_5_2_0  2.722436070859129
    bcon_0_1_5  cone_0_1_5_2_5  2.291
    bcon_0_1_5  cone_0_1_5_3_0  2.5833464174210414
    bcon_0_1_5  cone_0_1_5_3_5  2.999038611237573
    bcon_0_1_5  cone_0_1_5_4_0  1.8109999999999997
    bcon_0_1_5  cone_0_1_5_4_5  2.9624360708591295
    bcon_0_1_5  cone_0_1_5_5_0  1.9433464174210413
    bcon_0_1_5  cone_0_1_5_5_5  2.1910000000000003
    bcon_0_1_5  cone_0_1_5_6_0  1.613923554015046
    bcon_0_1_5  cone_0_1_5_6_4  0.11157794517579989
    bcon_0_1_5  cone_0_1_5_6_5  2.722436070859129
    bcon_0_1_5  cone_0_1_5_7_0  0.9109999999999998
    bcon_0_1_5  cone_0_1_5_7_2  0.11157794517579811
    bcon_0_1_5  cone_0_1_5_7_3  0.28685793247266744
    bcon_0_1_5  cone_0_1_5_7_4  0.2683987413444151
    bcon_0_1_5  cone_0_1_5_7_5  2.5833464174210423
    bcon_0_1_5  cone_0_1_5_8_0  1.8539235540150463
    bcon_0_1_5  cone_0_1_5_8_1  0.286857932472667
    bcon_0_1_5  cone_0_1_5_8_2  0.26839874134441466
    bcon_0_1_5  cone_0_1_5_8_3  0.05745833516118015
    bcon_0_1_5  cone_0_1_5_8_5  1.8109999999999997
    bcon_0_1_5  cone_0_1_5_9_0  2.3590386112375725
    bcon_0_1_5  cone_0_1_5_9_1  0.05745833516118015
    bcon_0_1_5  cone_0_1_5_9_5  1.9433464174210417
    bcon_0_1_5  cone_0_1_5_10_0  2.2910000000000004
    bcon_0_1_5  cone_0_1_5_10_5  1.6139235540150476
    bcon_0_1_5  cone_0_1_5_11_0  2.999038611237572
    bcon_0_1_5  cone_0_1_5_11_5  0.9109999999999998
    bcon_0_1_6  indeg_1_6  1
    bcon_0_1_6  outdeg_0_6  1
    bcon_0_1_6  cone_0_1_6_0_0  2.962436070859128
    bcon_0_1_6  cone_0_1_6_0_5  1.8539235540150463
    bcon_0_1_6  cone_0_1_6_1_0  2.1910000000000003
    bcon_0_1_6  cone_0_1_6_1_5  2.3590386112375716
    bcon_0_1_6  cone_0_1_6_2_0  2.722436070859129
    bcon_0_1_6  cone_0_1_6_2_5  2.291
    bcon_0_1_6  cone_0_1_6_3_0  2.5833464174210414
    bcon_0_1_6  cone_0_1_6_3_5  2.999038611237573
    bcon_0_1_6  cone_0_1_6_4_0  1.8109999999999997
    bcon_0_1_6  cone_0_1_6_4_5  2.9624360708591295
    bcon_0_1_6  cone_0_1_6_5_0  1.9433464174210413
    bcon_0_1_6  cone_0_1_6_5_5  2.1910000000000003
    bcon_0_1_6  cone_0_1_6_6_0  1.613923554015046
    bcon_0_1_6  cone_0_1_6_6_4  0.11157794517579989
    bcon_0_1_6  cone_0_1_6_6_5  2.722436070859129
    bcon_0_1_6  cone_0_1_6_7_0  0.9109999999999998
    bcon_0_1_6  cone_0_1_6_7_2  0.11157794517579811
    bcon_0_1_6  cone_0_1_6_7_3  0.28685793247266744
    bcon_0_1_6  cone_0_1_6_7_4  0.2683987413444151
    bcon_0_1_6  cone_0_1_6_7_5  2.5833464174210423
    bcon_0_1_6  cone_0_1_6_8_0  1.8539235540150463
    bcon_0_1_6  cone_0_1_6_8_1  0.286857932472667
    bcon_0_1_6  cone_0_1_6_8_2  0.26839874134441466
    bcon_0_1_6  cone_0_1_6_8_3  0.05745833516118015
    bcon_0_1_6  cone_0_1_6_8_5  1.8109999999999997
    bcon_0_1_6  cone_0_1_6_9_0  2.3590386112375725
    bcon_0_1_6  cone_0_1_6_9_1  0.05745833516118015
    bcon_0_1_6  cone_0_1_6_9_5  1.9433464174210417
    bcon_0_1_6  cone_0_1_6_10_0  2.2910000000000004
    bcon_0_1_6  cone_0_1_6_10_5  1.6139235540150476
    bcon_0_1_6  cone_0_1_6_11_0  2.999038611237572
    bcon_0_1_6  cone_0_1_6_11_5  0.9109999999999998
    bcon_0_1_7  indeg_1_7  1
    bcon_0_1_7  outdeg_0_7  1
    bcon_0_1_7  cone_0_1_7_0_0  2.962436070859128
    bcon_0_1_7  cone_0_1_7_0_5  1.8539235540150463
    bcon_0_1_7  cone_0_1_7_1_0  2.1910000000000003
    bcon_0_1_7  cone_0_1_7_1_5  2.3590386112375716
    bcon_0_1_7  cone_0_1_7_2_0  2.722436070859129
    bcon_0_1_7  cone_0_1_7_2_5  2.291
    bcon_0_1_7  cone_0_1_7_3_0  2.5833464174210414
    bcon_0_1_7  cone_0_1_7_3_5  2.999038611237573
    bcon_0_1_7  cone_0_1_7_4_0  1.8109999999999997
    bcon_0_1_7  cone_0_1_7_4_5  2.9624360708591295
    bcon_0_1_7  cone_0_1_7_5_0  1.9433464174210413
    bcon_0_1_7  cone_0_1_7_5_5  2.1910000000000003
    bcon_0_1_7  cone_0_1_7_6_0  1.613923554015046
    bcon_0_1_7  cone_0_1_7_6_4  0.11157794517579989
    bcon_0_1_7  cone_0_1_7_6_5  2.722436070859129
    bcon_0_1_7  cone_0_1_7_7_0  0.9109999999999998
    bcon_0_1_7  cone_0_1_7_7_2  0.11157794517579811
    bcon_0_1_7  cone_0_1_7_7_3  0.28685793247266744
    bcon_0_1_7  cone_0_1_7_7_4  0.2683987413444151
    bcon_0_1_7  cone_0_1_7_7_5  2.5833464174210423
    bcon_0_1_7  cone_0_1_7_8_0  1.8539235540150463
    bcon_0_1_7  cone_0_1_7_8_1  0.286857932472667
    bcon_0_1_7  cone_0_1_7_8_2  0.26839874134441466
    bcon_0_1_7  cone_0_1_7_8_3  0.05745833516118015
    bcon_0_1_7  cone_0_1_7_8_5  1.8109999999999997
    bcon_0_1_7  cone_0_1_7_9_0  2.3590386112375725
    bcon_0_1_7  cone_0_1_7_9_1  0.05745833516118015
    bcon_0_1_7  cone_0_1_7_9_5  1.9433464174210417
    bcon_0_1_7  cone_0_1_7_10_0  2.2910000000000004
    bcon_0_1_7  cone_0_1_7_10_5  1.6139235540150476
    bcon_0_1_7  cone_0_1_7_11_0  2.999038611237572
    bcon_0_1_7  cone_0_1_7_11_5  0.9109999999999998
    bcon_0_1_8  indeg_1_8  1
    bcon_0_1_8  outdeg_0_8  1
    bcon_0_1_8  cone_0_1_8_0_0  2.962436070859128
    bcon_0_1_8  cone_0_1_8_0_5  1.8539235540150463
    bcon_0_1_8  cone_0_1_8_1_0  2.1910000000000003
    bcon_0_1_8  cone_0_1_8_1_5  2.3590386112375716
    bcon_0_1_8  cone_0_1_8_2_0  2.722436070859129
    bcon_0_1_8  cone_0_1_8_2_5  2.291
    bcon_0_1_8  cone_0_1_8_3_0  2.5833464174210414
    bcon_0_1_8  cone_0_1_8_3_5  2.999038611237573
    bcon_0_1_8  cone_0_1_8_4_0  1.8109999999999997
    bcon_0_1_8  cone_0_1_8_4_5  2.9624360708591295
    bcon_0_1_8  cone_0_1_8_5_0  1.9433464174210413
    bcon_0_1_8  cone_0_1_8_5_5  2.1910000000000003
    bcon_0_1_8  cone_0_1_8_6_0  1.613923554015046
    bcon_0_1_8  cone_0_1_8_6_4  0.11157794517579989
    bcon_0_1_8  cone_0_1_8_6_5  2.722436070859129
    bcon_0_1_8  cone_0_1_8_7_0  0.9109999999999998
    bcon_0_1_8  cone_0_1_8_7_2  0.11157794517579811
    bcon_0_1_8  cone_0_1_8_7_3  0.28685793247266744
    bcon_0_1_8  cone_0_1_8_7_4  0.2683987413444151
    bcon_0_1_8  cone_0_1_8_7_5  2.5833464174210423
    bcon_0_1_8  cone_0_1_8_8_0  1.8539235540150463
    bcon_0_1_8  cone_0_1_8_8_1  0.286857932472667
    bcon_0_1_8  cone_0_1_8_8_2  0.26839874134441466
    bcon_0_1_8  cone_0_1_8_8_3  0.05745833516118015
    bcon_0_1_8  cone_0_1_8_8_5  1.8109999999999997
    bcon_0_1_8  cone_0_1_8_9_0  2.3590386112375725
    bcon_0_1_8  cone_0_1_8_9_1  0.05745833516118015
    bcon_0_1_8  cone_0_1_8_9_5  1.9433464174210417
    bcon_0_1_8  cone_0_1_8_10_0  2.2910000000000004
    bcon_0_1_8  cone_0_1_8_10_5  1.6139235540150476
    bcon_0_1_8  cone_0_1_8_11_0  2.999038611237572
    bcon_0_1_8  cone_0_1_8_11_5  0.9109999999999998
    bcon_0_1_9  indeg_1_9  1
    bcon_0_1_9  outdeg_0_9  1
    bcon_0_1_9  cone_0_1_9_0_0  2.962436070859128
    bcon_0_1_9  cone_0_1_9_0_5  1.8539235540150463
    bcon_0_1_9  cone_0_1_9_1_0  2.1910000000000003
    bcon_0_1_9  cone_0_1_9_1_5  2.3590386112375716
    bcon_0_1_9  cone_0_1_9_2_0  2.722436070859129
    bcon_0_1_9  cone_0_1_9_2_5  2.291
    bcon_0_1_9  cone_0_1_9_3_0  2.5833464174210414
    bcon_0_1_9  cone_0_1_9_3_5  2.999038611237573
    bcon_0_1_9  cone_0_1_9_4_0  1.8109999999999997
    bcon_0_1_9  cone_0_1_9_4_5  2.9624360708591295
    bcon_0_1_9  cone_0_1_9_5_0  1.9433464174210413
    bcon_0_1_9  cone_0_1_9_5_5  2.1910000000000003
    bcon_0_1_9  cone_0_1_9_6_0  1.613923554015046
    bcon_0_1_9  cone_0_1_9_6_4  0.11157794517579989
    bcon_0_1_9  cone_0_1_9_6_5  2.722436070859129
    bcon_0_1_9  cone_0_1_9_7_0  0.9109999999999998
    bcon_0_1_9  cone_0_1_9_7_2  0.11157794517579811
    bcon_0_1_9  cone_0_1_9_7_3  0.28685793247266744
    bcon_0_1_9  cone_0_1_9_7_4  0.2683987413444151
    bcon_0_1_9  cone_0_1_9_7_5  2.5833464174210423
    bcon_0_1_9  cone_0_1_9_8_0  1.8539235540150463
    bcon_0_1_9  cone_0_1_9_8_1  0.286857932472667
    bcon_0_1_9  cone_0_1_9_8_2  0.26839874134441466
    bcon_0_1_9  cone_0_1_9_8_3  0.05745833516118015
    bcon_0_1_9  cone_0_1_9_8_5  1.8109999999999997
    bcon_0_1_9  cone_0_1_9_9_0  2.3590386112375725
    bcon_0_1_9  cone_0_1_9_9_1  0.05745833516118015
    bcon_0_1_9  cone_0_1_9_9_5  1.9433464174210417
    bcon_0_1_9  cone_0_1_9_10_0  2.2910000000000004
    bcon_0_1_9  cone_0_1_9_10_5  1.6139235540150476
    bcon_0_1_9  cone_0_1_9_11_0  2.999038611237572
    bcon_0_1_9  cone_0_1_9_11_5  0.9109999999999998
    bcon_0_1_10  indeg_1_10  1
    bcon_0_1_10  outdeg_0_10  1
    bcon_0_1_10  cone_0_1_10_0_0  2.962436070859128
    bcon_0_1_10  cone_0_1_10_0_5  1.8539235540150463
    bcon_0_1_10  cone_0_1_10_1_0  2.1910000000000003
    bcon_0_1_10  cone_0_1_10_1_5  2.3590386112375716
    bcon_0_1_10  cone_0_1_10_2_0  2.722436070859129
    bcon_0_1_10  cone_0_1_10_2_5  2.291
    bcon_0_1_10  cone_0_1_10_3_0  2.5833464174210414
    bcon_0_1_10  cone_0_1_10_3_5  2.999038611237573
    bcon_0_1_10  cone_0_1_10_4_0  1.8109999999999997
    bcon_0_1_10  cone_0_1_10_4_5  2.9624360708591295
    bcon_0_1_10  cone_0_1_10_5_0  1.9433464174210413
    bcon_0_1_10  cone_0_1_10_5_5  2.1910000000000003
    bcon_0_1_10  cone_0_1_10_6_0  1.613923554015046
    bcon_0_1_10  cone_0_1_10_6_4  0.11157794517579989
    bcon_0_1_10  cone_0_1_10_6_5  2.722436070859129
    bcon_0_1_10  cone_0_1_10_7_0  0.9109999999999998
    bcon_0_1_10  cone_0_1_10_7_2  0.11157794517579811
    bcon_0_1_10  cone_0_1_10_7_3  0.28685793247266744
    bcon_0_1_10  cone_0_1_10_7_4  0.2683987413444151
    bcon_0_1_10  cone_0_1_10_7_5  2.5833464174210423
    bcon_0_1_10  cone_0_1_10_8_0  1.8539235540150463
    bcon_0_1_10  cone_0_1_10_8_1  0.286857932472667
    bcon_0_1_10  cone_0_1_10_8_2  0.26839874134441466
    bcon_0_1_10  cone_0_1_10_8_3  0.05745833516118015
    bcon_0_1_10  cone_0_1_10_8_5  1.8109999999999997
    bcon_0_1_10  cone_0_1_10_9_0  2.3590386112375725
    bcon_0_1_10  cone_0_1_10_9_1  0.05745833516118015
    bcon_0_1_10  cone_0_1_10_9_5  1.9433464174210417
    bcon_0_1_10  cone_0_1_10_10_0  2.2910000000000004
    bcon_0_1_10  cone_0_1_10_10_5  1.6139235540150476
    bcon_0_1_10  cone_0_1_10_11_0  2.999038611237572
    bcon_0_1_10  cone_0_1_10_11_5  0.9109999999999998
    bcon_0_1_11  indeg_1_11  1
    bcon_0_1_11  outdeg_0_11  1
    bcon_0_1_11  cone_0_1_11_0_0  2.962436070859128
    bcon_0_1_11  cone_0_1_11_0_5  1.8539235540150463
    bcon_0_1_11  cone_0_1_11_1_0  2.1910000000000003
    bcon_0_1_11  cone_0_1_11_1_5  2.3590386112375716
    bcon_0_1_11  cone_0_1_11_2_0  2.722436070859129
    bcon_0_1_11  cone_0_1_11_2_5  2.291
    bcon_0_1_11  cone_0_1_11_3_0  2.5833464174210414
    bcon_0_1_11  cone_0_1_11_3_5  2.999038611237573
    bcon_0_1_11  cone_0_1_11_4_0  1.8109999999999997
    bcon_0_1_11  cone_0_1_11_4_5  2.9624360708591295
    bcon_0_1_11  cone_0_1_11_5_0  1.9433464174210413
    bcon_0_1_11  cone_0_1_11_5_5  2.1910000000000003
    bcon_0_1_11  cone_0_1_11_6_0  1.613923554015046
    bcon_0_1_11  cone_0_1_11_6_4  0.11157794517579989
    bcon_0_1_11  cone_0_1_11_6_5  2.722436070859129
    bcon_0_1_11  cone_0_1_11_7_0  0.9109999999999998
    bcon_0_1_11  cone_0_1_11_7_2  0.11157794517579811
    bcon_0_1_11  cone_0_1_11_7_3  0.28685793247266744
    bcon_0_1_11  cone_0_1_11_7_4  0.2683987413444151
    bcon_0_1_11  cone_0_1_11_7_5  2.5833464174210423
    bcon_0_1_11  cone_0_1_11_8_0  1.8539235540150463
    bcon_0_1_11  cone_0_1_11_8_1  0.286857932472667
    bcon_0_1_11  cone_0_1_11_8_2  0.26839874134441466
    bcon_0_1_11  cone_0_1_11_8_3  0.05745833516118015
    bcon_0_1_11  cone_0_1_11_8_5  1.8109999999999997
    bcon_0_1_11  cone_0_1_11_9_0  2.3590386112375725
    bcon_0_1_11  cone_0_1_11_9_1  0.05745833516118015
    bcon_0_1_11  cone_0_1_11_9_5  1.9433464174210417
    bcon_0_1_11  cone_0_1_11_10_0  2.2910000000000004
    bcon_0_1_11  cone_0_1_11_10_5  1.6139235540150476
    bcon_0_1_11  cone_0_1_11_11_0  2.999038611237572
    bcon_0_1_11  cone_0_1_11_11_5  0.9109999999999998
    bcon_0_1_12  indeg_1_12  1
    bcon_0_1_12  outdeg_0_12  1
    bcon_0_1_12  cone_0_1_12_0_0  2.962436070859128
    bcon_0_1_12  cone_0_1_12_0_5  1.8539235540150463
    bcon_0_1_12  cone_0_1_12_1_0  2.1910000000000003
    bcon_0_1_12  cone_0_1_12_1_5  2.3590386112375716
    bcon_0_1_12  cone_0_1_12_2_0  2.722436070859129
    bcon_0_1_12  cone_0_1_12_2_5  2.291
    bcon_0_1_12  cone_0_1_12_3_0  2.5833464174210414
    bcon_0_1_12  cone_0_1_12_3_5  2.999038611237573
    bcon_0_1_12  cone_0_1_12_4_0  1.8109999999999997
    bcon_0_1_12  cone_0_1_12_4_5  2.9624360708591295
    bcon_0_1_12  cone_0_1_12_5_0  1.9433464174210413
    bcon_0_1_12  cone_0_1_12_5_5  2.1910000000000003
    bcon_0_1_12  cone_0_1_12_6_0  1.613923554015046
    bcon_0_1_12  cone_0_1_12_6_4  0.11157794517579989
    bcon_0_1_12  cone_0_1_12_6_5  2.722436070859129
    bcon_0_1_12  cone_0_1_12_7_0  0.9109999999999998
    bcon_0_1_12  cone_0_1_12_7_2  0.11157794517579811
    bcon_0_1_12  cone_0_1_12_7_3  0.28685793247266744
    bcon_0_1_12  cone_0_1_12_7_4  0.2683987413444151
    bcon_0_1_12  cone_0_1_12_7_5  2.5833464174210423
    bcon_0_1_12  cone_0_1_12_8_0  1.8539235540150463
    bcon_0_1_12  cone_0_1_12_8_1  0.286857932472667
    bcon_0_1_12  cone_0_1_12_8_2  0.26839874134441466
    bcon_0_1_12  cone_0_1_12_8_3  0.05745833516118015
    bcon_0_1_12  cone_0_1_12_8_5  1.8109999999999997
    bcon_0_1_12  cone_0_1_12_9_0  2.3590386112375725
    bcon_0_1_12  cone_0_1_12_9_1  0.05745833516118015
    bcon_0_1_12  cone_0_1_12_9_5  1.9433464174210417
    bcon_0_1_12  cone_0_1_12_10_0  2.2910000000000004
    bcon_0_1_12  cone_0_1_12_10_5  1.6139235540150476
    bcon_0_1_12  cone_0_1_12_11_0  2.999038611237572
    bcon_0_1_12  cone_0_1_12_11_5  0.9109999999999998
    bsweep_0_1_0_xp  sweep_0_1_0_xp_2  1.9289999999999998
    bsweep_0_1_0_xp  sweep_any_0_1_0  1
    bsweep_0_1_0_yp  sweep_0_1_0_yp_2  1.029
    bsweep_0_1_0_yp  sweep_any_0_1_0  1
    bsweep_0_1_1_xp  sweep_0_1_1_xp_0  1.9289999999999998
    bsweep_0_1_1_xp  sweep_0_1_1_xp_1  2.3689999999999998
    bsweep_0_1_1_xp  sweep_0_1_1_xp_2  1.9289999999999998
    bsweep_0_1_1_xp  sweep_any_0_1_1  1
    bsweep_0_1_1_xn  sweep_0_1_1_xn_0  2.4090000000000003
    bsweep_0_1_1_xn  sweep_0_1_1_xn_1  2.849
    bsweep_0_1_1_xn  sweep_0_1_1_xn_2  2.4090000000000003
    bsweep_0_1_1_xn  sweep_any_0_1_1  1
    bsweep_0_1_1_yp  sweep_0_1_1_yp_0  1.029
    bsweep_0_1_1_yp  sweep_0_1_1_yp_1  1.4689999999999999
    bsweep_0_1_1_yp  sweep_0_1_1_yp_2  1.029
    bsweep_0_1_1_yp  sweep_any_0_1_1  1
    bsweep_0_1_1_yn  sweep_0_1_1_yn_0  2.309
    bsweep_0_1_1_yn  sweep_0_1_1_yn_1  2.749
    bsweep_0_1_1_yn  sweep_0_1_1_yn_2  2.309
    bsweep_0_1_1_yn  sweep_any_0_1_1  1
    bsweep_0_1_2_xp  sweep_0_1_2_xp_0  1.9289999999999998
    bsweep_0_1_2_xp  sweep_0_1_2_xp_1  2.3689999999999998
    bsweep_0_1_2_xp  sweep_0_1_2_xp_2  1.9289999999999998
    bsweep_0_1_2_xp  sweep_any_0_1_2  1
    bsweep_0_1_2_xn  sweep_0_1_2_xn_0  2.4090000000000003
    bsweep_0_1_2_xn  sweep_0_1_2_xn_1  2.849
    bsweep_0_1_2_xn  sweep_0_1_2_xn_2  2.4090000000000003
    bsweep_0_1_2_xn  sweep_any_0_1_2  1
    bsweep_0_1_2_yp  sweep_0_1_2_yp_0  1.029
    bsweep_0_1_2_yp  sweep_0_1_2_yp_1  1.4689999999999999
    bsweep_0_1_2_yp  sweep_0_1_2_yp_2  1.029
    bsweep_0_1_2_yp  sweep_any_0_1_2  1
    bsweep_0_1_2_yn  sweep_0_1_2_yn_0  2.309
    bsweep_0_1_2_yn  sweep_0_1_2_yn_1  2.749
    bsweep_0_1_2_yn  sweep_0_1_2_yn_2  2.309
    bsweep_0_1_2_yn  sweep_any_0_1_2  1
    bsweep_0_1_3_xp  sweep_0_1_3_xp_0  1.9289999999999998
    bsweep_0_1_3_xp  sweep_0_1_3_xp_1  2.3689999999999998
    bsweep_0_1_3_xp  sweep_0_1_3_xp_2  1.9289999999999998
    bsweep_0_1_3_xp  sweep_any_0_1_3  1
    bsweep_0_1_3_xn  sweep_0_1_3_xn_0  2.4090000000000003
    bsweep_0_1_3_xn  sweep_0_1_3_xn_1  2.849
    bsweep_0_1_3_xn  sweep_0_1_3_xn_2  2.4090000000000003
    bsweep_0_1_3_xn  sweep_any_0_1_3  1
    bsweep_0_1_3_yp  sweep_0_1_3_yp_0  1.029
    bsweep_0_1_3_yp  sweep_0_1_3_yp_1  1.4689999999999999
    bsweep_0_1_3_yp  sweep_0_1_3_yp_2  1.029
    bsweep_0_1_3_yp  sweep_any_0_1_3  1
    bsweep_0_1_3_yn  sweep_0_1_3_yn_0  2.309
    bsweep_0_1_3_yn  sweep_0_1_3_yn_1  2.749
    bsweep_0_1_3_yn  sweep_0_1_3_yn_2  2.309
    bsweep_0_1_3_yn  sweep_any_0_1_3  1
    bsweep_0_1_4_xp  sweep_0_1_4_xp_0  1.9289999999999998
    bsweep_0_1_4_xp  sweep_0_1_4_xp_1  2.3689999999999998
    bsweep_0_1_4_xp  sweep_0_1_4_xp_2  1.9289999999999998
    bsweep_0_1_4_xp  sweep_any_0_1_4  1
    bsweep_0_1_4_xn  sweep_0_1_4_xn_0  2.4090000000000003
    bsweep_0_1_4_xn  sweep_0_1_4_xn_1  2.849
    bsweep_0_1_4_xn  sweep_0_1_4_xn_2  2.4090000000000003
    bsweep_0_1_4_xn  sweep_any_0_1_4  1
    bsweep_0_1_4_yp  sweep_0_1_4_yp_0  1.029
    bsweep_0_1_4_yp  sweep_0_1_4_yp_1  1.4689999999999999
    bsweep_0_1_4_yp  sweep_0_1_4_yp_2  1.029
    bsweep_0_1_4_yp  sweep_any_0_1_4  1
    bsweep_0_1_4_yn  sweep_0_1_4_yn_0  2.309
    bsweep_0_1_4_yn  sweep_0_1_4_yn_1  2.749
    bsweep_0_1_4_yn  sweep_0_1_4_yn_2  2.309
    bsweep_0_1_4_yn  sweep_any_0_1_4  1
    bsweep_0_1_5_xp  sweep_0_1_5_xp_0  1.9289999999999998
    bsweep_0_1_5_xp  sweep_0_1_5_xp_1  2.3689999999999998
    bsweep_0_1_5_xp  sweep_0_1_5_xp_2  1.9289999999999998
    bsweep_0_1_5_xp  sweep_any_0_1_5  1
    bsweep_0_1_5_xn  sweep_0_1_5_xn_0  2.4090000000000003
    bsweep_0_1_5_xn  sweep_0_1_5_xn_1  2.849
    bsweep_0_1_5_xn  sweep_0_1_5_xn_2  2.4090000000000003
    bsweep_0_1_5_xn  sweep_any_0_1_5  1
    bsweep_0_1_5_yp  sweep_0_1_5_yp_0  1.029
    bsweep_0_1_5_yp  sweep_0_1_5_yp_1  1.4689999999999999
    bsweep_0_1_5_yp  sweep_0_1_5_yp_2  1.029
    bsweep_0_1_5_yp  sweep_any_0_1_5  1
    bsweep_0_1_5_yn  sweep_0_1_5_yn_0  2.309
    bsweep_0_1_5_yn  sweep_0_1_5_yn_1  2.749
    bsweep_0_1_5_yn  sweep_0_1_5_yn_2  2.309
    bsweep_0_1_5_yn  sweep_any_0_1_5  1
    bsweep_0_1_6_xp  sweep_0_1_6_xp_0  1.9289999999999998
    bsweep_0_1_6_xp  sweep_0_1_6_xp_1  2.3689999999999998
    bsweep_0_1_6_xp  sweep_0_1_6_xp_2  1.9289999999999998
    bsweep_0_1_6_xp  sweep_any_0_1_6  1
    bsweep_0_1_6_xn  sweep_0_1_6_xn_0  2.4090000000000003
    bsweep_0_1_6_xn  sweep_0_1_6_xn_1  2.849
    bsweep_0_1_6_xn  sweep_0_1_6_xn_2  2.4090000000000003
    bsweep_0_1_6_xn  sweep_any_0_1_6  1
    bsweep_0_1_6_yp  sweep_0_1_6_yp_0  1.029
    bsweep_0_1_6_yp  sweep_0_1_6_yp_1  1.4689999999999999
    bsweep_0_1_6_yp  sweep_0_1_6_yp_2  1.029
    bsweep_0_1_6_yp  sweep_any_0_1_6  1
    bsweep_0_1_6_yn  sweep_0_1_6_yn_0  2.309
    bsweep_0_1_6_yn  sweep_0_1_6_yn_1  2.749
    bsweep_0_1_6_yn  sweep_0_1_6_yn_2  2.309
    bsweep_0_1_6_yn  sweep_any_0_1_6  1
    bsweep_0_1_7_xp  sweep_0_1_7_xp_0  1.9289999999999998
    bsweep_0_1_7_xp  sweep_0_1_7_xp_1  2.3689999999999998
    bsweep_0_1_7_xp  sweep_0_1_7_xp_2  1.9289999999999998
    bsweep_0_1_7_xp  sweep_any_0_1_7  1
    bsweep_0_1_7_xn  sweep_0_1_7_xn_0  2.4090000000000003
    bsweep_0_1_7_xn  sweep_0_1_7_xn_1  2.849
    bsweep_0_1_7_xn  sweep_0_1_7_xn_2  2.4090000000000003
    bsweep_0_1_7_xn  sweep_any_0_1_7  1
    bsweep_0_1_7_yp  sweep_0_1_7_yp_0  1.029
    bsweep_0_1_7_yp  sweep_0_1_7_yp_1  1.4689999999999999
    bsweep_0_1_7_yp  sweep_0_1_7_yp_2  1.029
    bsweep_0_1_7_yp  sweep_any_0_1_7  1
    bsweep_0_1_7_yn  sweep_0_1_7_yn_0  2.309
    bsweep_0_1_7_yn  sweep_0_1_7_yn_1  2.749
    bsweep_0_1_7_yn  sweep_0_1_7_yn_2  2.309
    bsweep_0_1_7_yn  sweep_any_0_1_7  1
    bsweep_0_1_8_xp  sweep_0_1_8_xp_0  1.9289999999999998
    bsweep_0_1_8_xp  sweep_0_1_8_xp_1  2.3689999999999998
    bsweep_0_1_8_xp  sweep_0_1_8_xp_2  1.9289999999999998
    bsweep_0_1_8_xp  sweep_any_0_1_8  1
    bsweep_0_1_8_xn  sweep_0_1_8_xn_0  2.4090000000000003
    bsweep_0_1_8_xn  sweep_0_1_8_xn_1  2.849
    bsweep_0_1_8_xn  sweep_0_1_8_xn_2  2.4090000000000003
    bsweep_0_1_8_xn  sweep_any_0_1_8  1
    bsweep_0_1_8_yp  sweep_0_1_8_yp_0  1.029
    bsweep_0_1_8_yp  sweep_0_1_8_yp_1  1.4689999999999999
    bsweep_0_1_8_yp  sweep_0_1_8_yp_2  1.029
    bsweep_0_1_8_yp  sweep_any_0_1_8  1
    bsweep_0_1_8_yn  sweep_0_1_8_yn_0  2.309
    bsweep_0_1_8_yn  sweep_0_1_8_yn_1  2.749
    bsweep_0_1_8_yn  sweep_0_1_8_yn_2  2.309
    bsweep_0_1_8_yn  sweep_any_0_1_8  1
    bsweep_0_1_9_xp  sweep_0_1_9_xp_0  1.9289999999999998
    bsweep_0_1_9_xp  sweep_0_1_9_xp_1  2.3689999999999998
    bsweep_0_1_9_xp  sweep_0_1_9_xp_2  1.9289999999999998
    bsweep_0_1_9_xp  sweep_any_0_1_9  1
    bsweep_0_1_9_xn  sweep_0_1_9_xn_0  2.4090000000000003
    bsweep_0_1_9_xn  sweep_0_1_9_xn_1  2.849
    bsweep_0_1_9_xn  sweep_0_1_9_xn_2  2.4090000000000003
    bsweep_0_1_9_xn  sweep_any_0_1_9  1
    bsweep_0_1_9_yp  sweep_0_1_9_yp_0  1.029
    bsweep_0_1_9_yp  sweep_0_1_9_yp_1  1.4689999999999999
    bsweep_0_1_9_yp  sweep_0_1_9_yp_2  1.029
    bsweep_0_1_9_yp  sweep_any_0_1_9  1
    bsweep_0_1_9_yn  sweep_0_1_9_yn_0  2.309
    bsweep_0_1_9_yn  sweep_0_1_9_yn_1  2.749
    bsweep_0_1_9_yn  sweep_0_1_9_yn_2  2.309
    bsweep_0_1_9_yn  sweep_any_0_1_9  1
    bsweep_0_1_10_xp  sweep_0_1_10_xp_0  1.9289999999999998
    bsweep_0_1_10_xp  sweep_0_1_10_xp_1  2.3689999999999998
    bsweep_0_1_10_xp  sweep_0_1_10_xp_2  1.9289999999999998
    bsweep_0_1_10_xp  sweep_any_0_1_10  1
    bsweep_0_1_10_xn  sweep_0_1_10_xn_0  2.4090000000000003
    bsweep_0_1_10_xn  sweep_0_1_10_xn_1  2.849
    bsweep_0_1_10_xn  sweep_0_1_10_xn_2  2.4090000000000003
    bsweep_0_1_10_xn  sweep_any_0_1_10  1
    bsweep_0_1_10_yp  sweep_0_1_10_yp_0  1.029
    bsweep_0_1_10_yp  sweep_0_1_10_yp_1  1.4689999999999999
    bsweep_0_1_10_yp  sweep_0_1_10_yp_2  1.029
    bsweep_0_1_10_yp  sweep_any_0_1_10  1
    bsweep_0_1_10_yn  sweep_0_1_10_yn_0  2.309
    bsweep_0_1_10_yn  sweep_0_1_10_yn_1  2.749
    bsweep_0_1_10_yn  sweep_0_1_10_yn_2  2.309
    bsweep_0_1_10_yn  sweep_any_0_1_10  1
    bsweep_0_1_11_xp  sweep_0_1_11_xp_0  1.9289999999999998
    bsweep_0_1_11_xp  sweep_0_1_11_xp_1  2.3689999999999998
    bsweep_0_1_11_xp  sweep_0_1_11_xp_2  1.9289999999999998
    bsweep_0_1_11_xp  sweep_any_0_1_11  1
    bsweep_0_1_11_xn  sweep_0_1_11_xn_0  2.4090000000000003
    bsweep_0_1_11_xn  sweep_0_1_11_xn_1  2.849
    bsweep_0_1_11_xn  sweep_0_1_11_xn_2  2.4090000000000003
    bsweep_0_1_11_xn  sweep_any_0_1_11  1
    bsweep_0_1_11_yp  sweep_0_1_11_yp_0  1.029
    bsweep_0_1_11_yp  sweep_0_1_11_yp_1  1.4689999999999999
    bsweep_0_1_11_yp  sweep_0_1_11_yp_2  1.029
    bsweep_0_1_11_yp  sweep_any_0_1_11  1
    bsweep_0_1_11_yn  sweep_0_1_11_yn_0  2.309
    bsweep_0_1_11_yn  sweep_0_1_11_yn_1  2.749
    bsweep_0_1_11_yn  sweep_0_1_11_yn_2  2.309
    bsweep_0_1_11_yn  sweep_any_0_1_11  1
    N         obj       1
    N         horizon_0  1
    N         horizon_1  1
    N         horizon_2  1
    btar_0_1  target_0_1_0  0.671
    btar_0_1  target_0_1_1  1.251
    btar_0_1  target_0_1_2  1.611
    btar_0_1  target_0_1_3  1.951
    btar_0_1  target_once_0  1
    btar_0_1  horizon_0  -1
    btar_0_2  target_0_2_0  0.671
    btar_0_2  target_0_2_1  1.251
    btar_0_2  target_0_2_2  1.611
    btar_0_2  target_0_2_3  1.951
    btar_0_2  target_once_0  1
    btar_0_2  horizon_0  -2
    btar_0_3  target_0_3_0  0.671
    btar_0_3  target_0_3_1  1.251
    btar_0_3  target_0_3_2  1.611
    btar_0_3  target_0_3_3  1.951
    btar_0_3  target_once_0  1
    btar_0_3  horizon_0  -3
    btar_0_4  target_0_4_0  0.671
    btar_0_4  target_0_4_1  1.251
    btar_0_4  target_0_4_2  1.611
    btar_0_4  target_0_4_3  1.951
    btar_0_4  target_once_0  1
    btar_0_4  horizon_0  -4
    btar_0_5  target_0_5_0  0.671
    btar_0_5  target_0_5_1  1.251
    btar_0_5  target_0_5_2  1.611
    btar_0_5  target_0_5_3  1.951
    btar_0_5  target_once_0  1
    btar_0_5  horizon_0  -5
    btar_0_6  target_0_6_0  0.671
    btar_0_6  target_0_6_1  1.251
    btar_0_6  target_0_6_2  1.611
    btar_0_6  target_0_6_3  1.951
    btar_0_6  target_once_0  1
    btar_0_6  horizon_0  -6
    btar_0_7  target_0_7_0  0.671
    btar_0_7  target_0_7_1  1.251
    btar_0_7  target_0_7_2  1.611
    btar_0_7  target_0_7_3  1.951
    btar_0_7  target_once_0  1
    btar_0_7  horizon_0  -7
    btar_0_8  target_0_8_0  0.671
    btar_0_8  target_0_8_1  1.251
    btar_0_8  target_0_8_2  1.611
    btar_0_8  target_0_8_3  1.951
    btar_0_8  target_once_0  1
    btar_0_8  horizon_0  -8
    btar_0_9  target_0_9_0  0.671
    btar_0_9  target_0_9_1  1.251
    btar_0_9  target_0_9_2  1.611
    btar_0_9  target_0_9_3  1.951
    btar_0_9  target_once_0  1
    btar_0_9  horizon_0  -9
    btar_0_10  target_0_10_0  0.671
    btar_0_10  target_0_10_1  1.251
    btar_0_10  target_0_10_2  1.611
    btar_0_10  target_0_10_3  1.951
    btar_0_10  target_once_0  1
    btar_0_10  horizon_0  -10
    btar_0_11  target_0_11_0  0.671
    btar_0_11  target_0_11_1  1.251
    btar_0_11  target_0_11_2  1.611
    btar_0_11  target_0_11_3  1.951
    btar_0_11  target_once_0  1
    btar_0_11  horizon_0  -11
    btar_0_12  target_0_12_0  0.671
    btar_0_12  target_0_12_1  1.251
    btar_0_12  target_0_12_2  1.611
    btar_0_12  target_0_12_3  1.951
    btar_0_12  target_once_0  1
    btar_0_12  horizon_0  -12
    btar_1_2  target_1_2_0  0.7410000000000001
    btar_1_2  target_1_2_1  0.6109999999999998
    btar_1_2  target_1_2_2  1.611
    btar_1_2  target_1_2_3  2.571
    btar_1_2  target_once_1  1
    btar_1_2  horizon_1  -2
    btar_1_3  target_1_3_0  0.7410000000000001
    btar_1_3  target_1_3_1  0.6109999999999998
    btar_1_3  target_1_3_2  1.611
    btar_1_3  target_1_3_3  2.571
    btar_1_3  target_once_1  1
    btar_1_3  horizon_1  -3
    btar_1_4  target_1_4_0  0.7410000000000001
    btar_1_4  target_1_4_1  0.6109999999999998
    btar_1_4  target_1_4_2  1.611
    btar_1_4  target_1_4_3  2.571
    btar_1_4  target_once_1  1
    btar_1_4  horizon_1  -4
    btar_1_5  target_1_5_0  0.7410000000000001
    btar_1_5  target_1_5_1  0.6109999999999998
    btar_1_5  target_1_5_2  1.611
    btar_1_5  target_1_5_3  2.571
    btar_1_5  target_once_1  1
    btar_1_5  horizon_1  -5
    btar_1_6  target_1_6_0  0.7410000000000001
    btar_1_6  target_1_6_1  0.6109999999999998
    btar_1_6  target_1_6_2  1.611
    btar_1_6  target_1_6_3  2.571
    btar_1_6  target_once_1  1
    btar_1_6  horizon_1  -6
    btar_1_7  target_1_7_0  0.7410000000000001
    btar_1_7  target_1_7_1  0.6109999999999998
    btar_1_7  target_1_7_2  1.611
    btar_1_7  target_1_7_3  2.571
    btar_1_7  target_once_1  1
    btar_1_7  horizon_1  -7
    btar_1_8  target_1_8_0  0.7410000000000001
    btar_1_8  target_1_8_1  0.6109999999999998
    btar_1_8  target_1_8_2  1.611
    btar_1_8  target_1_8_3  2.571
    btar_1_8  target_once_1  1
    btar_1_8  horizon_1  -8
    btar_1_9  target_1_9_0  0.7410000000000001
    btar_1_9  target_1_9_1  0.6109999999999998
    btar_1_9  target_1_9_2  1.611
    btar_1_9  target_1_9_3  2.571
    btar_1_9  target_once_1  1
    btar_1_9  horizon_1  -9
    btar_1_10  target_1_10_0  0.7410000000000001
    btar_1_10  target_1_10_1  0.6109999999999998
    btar_1_10  target_1_10_2  1.611
    btar_1_10  target_1_10_3  2.571
    btar_1_10  target_once_1  1
    btar_1_10  horizon_1  -10
    btar_1_11  target_1_11_0  0.7410000000000001
    btar_1_11  target_1_11_1  0.6109999999999998
    btar_1_11  target_1_11_2  1.611
    btar_1_11  target_1_11_3  2.571
    btar_1_11  target_once_1  1
    btar_1_11  horizon_1  -11
    btar_1_12  target_1_12_0  0.7410000000000001
    btar_1_12  target_1_12_1  0.6109999999999998
    btar_1_12  target_1_12_2  1.611
    btar_1_12  target_1_12_3  2.571
    btar_1_12  target_once_1  1
    btar_1_12  horizon_1  -12
    btar_2_3  target_2_3_0  0.29100000000000004
    btar_2_3  target_2_3_1  0.10099999999999998
    btar_2_3  target_2_3_2  2.061
    btar_2_3  target_2_3_3  3.201
    btar_2_3  target_once_2  1
    btar_2_3  horizon_2  -3
    btar_2_4  target_2_4_0  0.29100000000000004
    btar_2_4  target_2_4_1  0.10099999999999998
    btar_2_4  target_2_4_2  2.061
    btar_2_4  target_2_4_3  3.201
    btar_2_4  target_once_2  1
    btar_2_4  horizon_2  -4
    btar_2_5  target_2_5_0  0.29100000000000004
    btar_2_5  target_2_5_1  0.10099999999999998
    btar_2_5  target_2_5_2  2.061
    btar_2_5  target_2_5_3  3.201
    btar_2_5  target_once_2  1
    btar_2_5  horizon_2  -5
    btar_2_6  target_2_6_0  0.29100000000000004
    btar_2_6  target_2_6_1  0.10099999999999998
    btar_2_6  target_2_6_2  2.061
    btar_2_6  target_2_6_3  3.201
    btar_2_6  target_once_2  1
    btar_2_6  horizon_2  -6
    btar_2_7  target_2_7_0  0.29100000000000004
    btar_2_7  target_2_7_1  0.10099999999999998
    btar_2_7  target_2_7_2  2.061
    btar_2_7  target_2_7_3  3.201
    btar_2_7  target_once_2  1
    btar_2_7  horizon_2  -7
    btar_2_8  target_2_8_0  0.29100000000000004
    btar_2_8  target_2_8_1  0.10099999999999998
    btar_2_8  target_2_8_2  2.061
    btar_2_8  target_2_8_3  3.201
    btar_2_8  target_once_2  1
    btar_2_8  horizon_2  -8
    btar_2_9  target_2_9_0  0.29100000000000004
    btar_2_9  target_2_9_1  0.10099999999999998
    btar_2_9  target_2_9_2  2.061
    btar_2_9  target_2_9_3  3.201
    btar_2_9  target_once_2  1
    btar_2_9  horizon_2  -9
    btar_2_10  target_2_10_0  0.29100000000000004
    btar_2_10  target_2_10_1  0.10099999999999998
    btar_2_10  target_2_10_2  2.061
    btar_2_10  target_2_10_3  3.201
    btar_2_10  target_once_2  1
    btar_2_10  horizon_2  -10
    btar_2_11  target_2_11_0  0.29100000000000004
    btar_2_11  target_2_11_1  0.10099999999999998
    btar_2_11  target_2_11_2  2.061
    btar_2_11  target_2_11_3  3.201
    btar_2_11  target_once_2  1
    btar_2_11  horizon_2  -11
    btar_2_12  target_2_12_0  0.29100000000000004
    btar_2_12  target_2_12_1  0.10099999999999998
    btar_2_12  target_2_12_2  2.061
    btar_2_12  target_2_12_3  3.201
    btar_2_12  target_once_2  1
    btar_2_12  horizon_2  -12
    MARKER0005  'MARKER'  'INTEND'
    aabs_1_0  obj       0.1
    aabs_1_0  aabs_p_1_0  1
    aabs_1_0  aabs_n_1_0  1
    aabs_1_1  obj       0.1
    aabs_1_1  aabs_p_1_1  1
    aabs_1_1  aabs_n_1_1  1
    aabs_1_2  obj       0.1
    aabs_1_2  aabs_p_1_2  1
    aabs_1_2  aabs_n_1_2  1
    aabs_1_3  obj       0.1
    aabs_1_3  aabs_p_1_3  1
    aabs_1_3  aabs_n_1_3  1
    aabs_1_4  obj       0.1
    aabs_1_4  aabs_p_1_4  1
    aabs_1_4  aabs_n_1_4  1
    aabs_1_5  obj       0.1
    aabs_1_5  aabs_p_1_5  1
    aabs_1_5  aabs_n_1_5  1
    aabs_1_6  obj       0.1
    aabs_1_6  aabs_p_1_6  1
    aabs_1_6  aabs_n_1_6  1
    aabs_1_7  obj       0.1
    aabs_1_7  aabs_p_1_7  1
    aabs_1_7  aabs_n_1_7  1
    aabs_1_8  obj       0.1
    aabs_1_8  aabs_p_1_8  1
    aabs_1_8  aabs_n_1_8  1
    aabs_1_9  obj       0.1
    aabs_1_9  aabs_p_1_9  1
    aabs_1_9  aabs_n_1_9  1
    aabs_1_10  obj       0.1
    aabs_1_10  aabs_p_1_10  1
    aabs_1_10  aabs_n_1_10  1
    aabs_1_11  obj       0.1
    aabs_1_11  aabs_p_1_11  1
    aabs_1_11  aabs_n_1_11  1
RHS
    RHS       ori_onehot_0_0  1
    RHS       ori_onehot_0_1  1
    RHS       ori_onehot_0_2  1
    RHS       ori_onehot_0_3  1
    RHS       ori_onehot_0_4  1
    RHS       ori_onehot_0_5  1
    RHS       ori_onehot_0_6  1
    RHS       ori_onehot_0_7  1
    RHS       ori_onehot_0_8  1
    RHS       ori_onehot_0_9  1
    RHS       ori_onehot_0_10  1
    RHS       ori_onehot_0_11  1
    RHS       ori_onehot_0_12  1
    RHS       ori_onehot_1_0  1
    RHS       ori_onehot_1_1  1
    RHS       ori_onehot_1_2  1
    RHS       ori_onehot_1_3  1
    RHS       ori_onehot_1_4  1
    RHS       ori_onehot_1_5  1
    RHS       ori_onehot_1_6  1
    RHS       ori_onehot_1_7  1
    RHS       ori_onehot_1_8  1
    RHS       ori_onehot_1_9  1
    RHS       ori_onehot_1_10  1
    RHS       ori_onehot_1_11  1
    RHS       ori_onehot_1_12  1
    RHS       lead_x_up_1_1_0  0.44
    RHS       lead_x_lo_1_1_0  0.88
    RHS       lead_y_up_1_1_0  0.44
    RHS       lead_y_lo_1_1_0  0.44
    RHS       lead_x_up_1_1_1  0.44
    RHS       lead_x_lo_1_1_1  0.821051177665153
    RHS       lead_y_up_1_1_1  0.44
    RHS       lead_y_lo_1_1_1  0.6599999999999999
    RHS       lead_x_up_1_1_2  0.44
    RHS       lead_x_lo_1_1_2  0.66
    RHS       lead_y_up_1_1_2  0.44
    RHS       lead_y_lo_1_1_2  0.821051177665153
    RHS       lead_x_up_1_1_3  0.44
    RHS       lead_x_lo_1_1_3  0.44
    RHS       lead_y_up_1_1_3  0.44
    RHS       lead_y_lo_1_1_3  0.88
    RHS       lead_x_up_1_1_4  0.6599999999999999
    RHS       lead_x_lo_1_1_4  0.44
    RHS       lead_y_up_1_1_4  0.44
    RHS       lead_y_lo_1_1_4  0.821051177665153
    RHS       lead_x_up_1_1_5  0.821051177665153
    RHS       lead_x_lo_1_1_5  0.44
    RHS       lead_y_up_1_1_5  0.44
    RHS       lead_y_lo_1_1_5  0.6599999999999999
    RHS       lead_x_up_1_1_6  0.88
    RHS       lead_x_lo_1_1_6  0.44
    RHS       lead_y_up_1_1_6  0.44
    RHS       lead_y_lo_1_1_6  0.44
    RHS       lead_x_up_1_1_7  0.821051177665153
    RHS       lead_x_lo_1_1_7  0.44
    RHS       lead_y_up_1_1_7  0.6599999999999999
    RHS       lead_y_lo_1_1_7  0.44
    RHS       lead_x_up_1_1_8  0.6600000000000001
    RHS       lead_x_lo_1_1_8  0.44
    RHS       lead_y_up_1_1_8  0.8210511776651529
    RHS       lead_y_lo_1_1_8  0.44
    RHS       lead_x_up_1_1_9  0.44
    RHS       lead_x_lo_1_1_9  0.44
    RHS       lead_y_up_1_1_9  0.88
    RHS       lead_y_lo_1_1_9  0.44
    RHS       lead_x_up_1_1_10  0.44
    RHS       lead_x_lo_1_1_10  0.66
    RHS       lead_y_up_1_1_10  0.821051177665153
    RHS       lead_y_lo_1_1_10  0.44
    RHS       lead_x_up_1_1_11  0.44
    RHS       lead_x_lo_1_1_11  0.8210511776651529
    RHS       lead_y_up_1_1_11  0.6600000000000001
    RHS       lead_y_lo_1_1_11  0.44
    RHS       lead_x_up_1_2_0  0.44
    RHS       lead_x_lo_1_2_0  0.88
    RHS       lead_y_up_1_2_0  0.44
    RHS       lead_y_lo_1_2_0  0.44
    RHS       lead_x_up_1_2_1  0.44
    RHS       lead_x_lo_1_2_1  0.821051177665153
    RHS       lead_y_up_1_2_1  0.44
    RHS       lead_y_lo_1_2_1  0.6599999999999999
    RHS       lead_x_up_1_2_2  0.44
    RHS       lead_x_lo_1_2_2  0.66
    RHS       lead_y_up_1_2_2  0.44
    RHS       lead_y_lo_1_2_2  0.821051177665153
    RHS       lead_x_up_1_2_3  0.44
    RHS       lead_x_lo_1_2_3  0.44
    RHS       lead_y_up_1_2_3  0.44
    RHS       lead_y_lo_1_2_3  0.88
    RHS       lead_x_up_1_2_4  0.6599999999999999
    RHS       lead_x_lo_1_2_4  0.44
    RHS       lead_y_up_1_2_4  0.44
    RHS       lead_y_lo_1_2_4  0.821051177665153
    RHS       lead_x_up_1_2_5  0.821051177665153
    RHS       lead_x_lo_1_2_5  0.44
    RHS       lead_y_up_1_2_5  0.44
    RHS       lead_y_lo_1_2_5  0.6599999999999999
    RHS       lead_x_up_1_2_6  0.88
    RHS       lead_x_lo_1_2_6  0.44
    RHS       lead_y_up_1_2_6  0.44
    RHS       lead_y_lo_1_2_6  0.44
    RHS       lead_x_up_1_2_7  0.821051177665153
    RHS       lead_x_lo_1_2_7  0.44
    RHS       lead_y_up_1_2_7  0.6599999999999999
    RHS       lead_y_lo_1_2_7  0.44
    RHS       lead_x_up_1_2_8  0.6600000000000001
    RHS       lead_x_lo_1_2_8  0.44
    RHS       lead_y_up_1_2_8  0.8210511776651529
    RHS       lead_y_lo_1_2_8  0.44
    RHS       lead_x_up_1_2_9  0.44
    RHS       lead_x_lo_1_2_9  0.44
    RHS       lead_y_up_1_2_9  0.88
    RHS       lead_y_lo_1_2_9  0.44
    RHS       lead_x_up_1_2_10  0.44
    RHS       lead_x_lo_1_2_10  0.66
    RHS       lead_y_up_1_2_10  0.821051177665153
    RHS       lead_y_lo_1_2_10  0.44
    RHS       lead_x_up_1_2_11  0.44
    RHS       lead_x_lo_1_2_11  0.8210511776651529
    RHS       lead_y_up_1_2_11  0.6600000000000001
    RHS       lead_y_lo_1_2_11  0.44
    RHS       lead_x_up_1_3_0  0.44
    RHS       lead_x_lo_1_3_0  0.88
    RHS       lead_y_up_1_3_0  0.44
    RHS       lead_y_lo_1_3_0  0.44
    RHS       lead_x_up_1_3_1  0.44
    RHS       lead_x_lo_1_3_1  0.821051177665153
    RHS       lead_y_up_1_3_1  0.44
    RHS       lead_y_lo_1_3_1  0.6599999999999999
    RHS       lead_x_up_1_3_2  0.44
    RHS       lead_x_lo_1_3_2  0.66
    RHS       lead_y_up_1_3_2  0.44
    RHS       lead_y_lo_1_3_2  0.821051177665153
    RHS       lead_x_up_1_3_3  0.44
    RHS       lead_x_lo_1_3_3  0.44
    RHS       lead_y_up_1_3_3  0.44
    RHS       lead_y_lo_1_3_3  0.88
    RHS       lead_x_up_1_3_4  0.6599999999999999
    RHS       lead_x_lo_1_3_4  0.44
    RHS       lead_y_up_1_3_4  0.44
    RHS       lead_y_lo_1_3_4  0.821051177665153
    RHS       lead_x_up_1_3_5  0.821051177665153
    RHS       lead_x_lo_1_3_5  0.44
    RHS       lead_y_up_1_3_5  0.44
    RHS       lead_y_lo_1_3_5  0.6599999999999999
    RHS       lead_x_up_1_3_6  0.88
    RHS       lead_x_lo_1_3_6  0.44
    RHS       lead_y_up_1_3_6  0.44
    RHS       lead_y_lo_1_3_6  0.44
    RHS       lead_x_up_1_3_7  0.821051177665153
    RHS       lead_x_lo_1_3_7  0.44
    RHS       lead_y_up_1_3_7  0.6599999999999999
    RHS       lead_y_lo_1_3_7  0.44
    RHS       lead_x_up_1_3_8  0.6600000000000001
    RHS       lead_x_lo_1_3_8  0.44
    RHS       lead_y_up_1_3_8  0.8210511776651529
    RHS       lead_y_lo_1_3_8  0.44
    RHS       lead_x_up_1_3_9  0.44
    RHS       lead_x_lo_1_3_9  0.44
    RHS       lead_y_up_1_3_9  0.88
    RHS       lead_y_lo_1_3_9  0.44
    RHS       lead_x_up_1_3_10  0.44
    RHS       lead_x_lo_1_3_10  0.66
    RHS       lead_y_up_1_3_10  0.821051177665153
    RHS       lead_y_lo_1_3_10  0.44
    RHS       lead_x_up_1_3_11  0.44
    RHS       lead_x_lo_1_3_11  0.8210511776651529
    RHS       lead_y_up_1_3_11  0.6600000000000001
    RHS       lead_y_lo_1_3_11  0.44
    RHS       lead_x_up_1_4_0  0.44
    RHS       lead_x_lo_1_4_0  0.88
    RHS       lead_y_up_1_4_0  0.44
    RHS       lead_y_lo_1_4_0  0.44
    RHS       lead_x_up_1_4_1  0.44
    RHS       lead_x_lo_1_4_1  0.821051177665153
    RHS       lead_y_up_1_4_1  0.44
    RHS       lead_y_lo_1_4_1  0.6599999999999999
    RHS       lead_x_up_1_4_2  0.44
    RHS       lead_x_lo_1_4_2  0.66
    RHS       lead_y_up_1_4_2  0.44
    RHS       lead_y_lo_1_4_2  0.821051177665153
    RHS       lead_x_up_1_4_3  0.44
    RHS       lead_x_lo_1_4_3  0.44
    RHS       lead_y_up_1_4_3  0.44
    RHS       lead_y_lo_1_4_3  0.88
    RHS       lead_x_up_1_4_4  0.6599999999999999
    RHS       lead_x_lo_1_4_4  0.44
    RHS       lead_y_up_1_4_4  0.44
    RHS       lead_y_lo_1_4_4  0.821051177665153
    RHS       lead_x_up_1_4_5  0.821051177665153
    RHS       lead_x_lo_1_4_5  0.44
    RHS       lead_y_up_1_4_5  0.44
    RHS       lead_y_lo_1_4_5  0.6599999999999999
    RHS       lead_x_up_1_4_6  0.88
    RHS       lead_x_lo_1_4_6  0.44
    RHS       lead_y_up_1_4_6  0.44
    RHS       lead_y_lo_1_4_6  0.44
    RHS       lead_x_up_1_4_7  0.821051177665153
    RHS       lead_x_lo_1_4_7  0.44
    RHS       lead_y_up_1_4_7  0.6599999999999999
    RHS       lead_y_lo_1_4_7  0.44
    RHS       lead_x_up_1_4_8  0.6600000000000001
    RHS       lead_x_lo_1_4_8  0.44
    RHS       lead_y_up_1_4_8  0.8210511776651529
    RHS       lead_y_lo_1_4_8  0.44
    RHS       lead_x_up_1_4_9  0.44
    RHS       lead_x_lo_1_4_9  0.44
    RHS       lead_y_up_1_4_9  0.88
    RHS       lead_y_lo_1_4_9  0.44
    RHS       lead_x_up_1_4_10  0.44
    RHS       lead_x_lo_1_4_10  0.66
    RHS       lead_y_up_1_4_10  0.821051177665153
    RHS       lead_y_lo_1_4_10  0.44
    RHS       lead_x_up_1_4_11  0.44
    RHS       lead_x_lo_1_4_11  0.8210511776651529
    RHS       lead_y_up_1_4_11  0.6600000000000001
    RHS       lead_y_lo_1_4_11  0.44
    RHS       lead_x_up_1_5_0  0.44
    RHS       lead_x_lo_1_5_0  0.88
    RHS       lead_y_up_1_5_0  0.44
    RHS       lead_y_lo_1_5_0  0.44
    RHS       lead_x_up_1_5_1  0.44
    RHS       lead_x_lo_1_5_1  0.821051177665153
    RHS       lead_y_up_1_5_1  0.44
    RHS       lead_y_lo_1_5_1  0.6599999999999999
    RHS       lead_x_up_1_5_2  0.44
    RHS       lead_x_lo_1_5_2  0.66
    RHS       lead_y_up_1_5_2  0.44
    RHS       lead_y_lo_1_5_2  0.821051177665153
    RHS       lead_x_up_1_5_3  0.44
    RHS       lead_x_lo_1_5_3  0.44
    RHS       lead_y_up_1_5_3  0.44
    RHS       lead_y_lo_1_5_3  0.88
    RHS       lead_x_up_1_5_4  0.6599999999999999
    RHS       lead_x_lo_1_5_4  0.44
    RHS       lead_y_up_1_5_4  0.44
    RHS       lead_y_lo_1_5_4  0.821051177665153
    RHS       lead_x_up_1_5_5  0.821051177665153
    RHS       lead_x_lo_1_5_5  0.44
    RHS       lead_y_up_1_5_5  0.44
    RHS       lead_y_lo_1_5_5  0.6599999999999999
    RHS       lead_x_up_1_5_6  0.88
    RHS       lead_x_lo_1_5_6  0.44
    RHS       lead_y_up_1_5_6  0.44
    RHS       lead_y_lo_1_5_6  0.44
    RHS       lead_x_up_1_5_7  0.821051177665153
    RHS       lead_x_lo_1_5_7  0.44
    RHS       lead_y_up_1_5_7  0.6599999999999999
    RHS       lead_y_lo_1_5_7  0.44
    RHS       lead_x_up_1_5_8  0.6600000000000001
    RHS       lead_x_lo_1_5_8  0.44
    RHS       lead_y_up_1_5_8  0.8210511776651529
    RHS       lead_y_lo_1_5_8  0.44
    RHS       lead_x_up_1_5_9  0.44
    RHS       lead_x_lo_1_5_9  0.44
    RHS       lead_y_up_1_5_9  0.88
    RHS       lead_y_lo_1_5_9  0.44
    RHS       lead_x_up_1_5_10  0.44
    RHS       lead_x_lo_1_5_10  0.66
    RHS       lead_y_up_1_5_10  0.821051177665153
    RHS       lead_y_lo_1_5_10  0.44
    RHS       lead_x_up_1_5_11  0.44
    RHS       lead_x_lo_1_5_11  0.8210511776651529
    RHS       lead_y_up_1_5_11  0.6600000000000001
    RHS       lead_y_lo_1_5_11  0.44
    RHS       lead_x_up_1_6_0  0.44
    RHS       lead_x_lo_1_6_0  0.88
    RHS       lead_y_up_1_6_0  0.44
    RHS       lead_y_lo_1_6_0  0.44
    RHS       lead_x_up_1_6_1  0.44
    RHS       lead_x_lo_1_6_1  0.821051177665153
    RHS       lead_y_up_1_6_1  0.44
    RHS       lead_y_lo_1_6_1  0.6599999999999999
    RHS       lead_x_up_1_6_2  0.44
    RHS       lead_x_lo_1_6_2  0.66
    RHS       lead_y_up_1_6_2  0.44
    RHS       lead_y_lo_1_6_2  0.821051177665153
    RHS       lead_x_up_1_6_3  0.44
    RHS       lead_x_lo_1_6_3  0.44
    RHS       lead_y_up_1_6_3  0.44
    RHS       lead_y_lo_1_6_3  0.88
    RHS       lead_x_up_1_6_4  0.6599999999999999
    RHS       lead_x_lo_1_6_4  0.44
    RHS       lead_y_up_1_6_4  0.44
    RHS       lead_y_lo_1_6_4  0.821051177665153
    RHS       lead_x_up_1_6_5  0.821051177665153
    RHS       lead_x_lo_1_6_5  0.44
    RHS       lead_y_up_1_6_5  0.44
    RHS       lead_y_lo_1_6_5  0.6599999999999999
    RHS       lead_x_up_1_6_6  0.88
    RHS       lead_x_lo_1_6_6  0.44
    RHS       lead_y_up_1_6_6  0.44
    RHS       lead_y_lo_1_6_6  0.44
    RHS       lead_x_up_1_6_7  0.821051177665153
    RHS       lead_x_lo_1_6_7  0.44
    RHS       lead_y_up_1_6_7  0.6599999999999999
    RHS       lead_y_lo_1_6_7  0.44
    RHS       lead_x_up_1_6_8  0.6600000000000001
    RHS       lead_x_lo_1_6_8  0.44
    RHS       lead_y_up_1_6_8  0.8210511776651529
    RHS       lead_y_lo_1_6_8  0.44
    RHS       lead_x_up_1_6_9  0.44
    RHS       lead_x_lo_1_6_9  0.44
    RHS       lead_y_up_1_6_9  0.88
    RHS       lead_y_lo_1_6_9  0.44
    RHS       lead_x_up_1_6_10  0.44
    RHS       lead_x_lo_1_6_10  0.66
    RHS       lead_y_up_1_6_10  0.821051177665153
    RHS       lead_y_lo_1_6_10  0.44
    RHS       lead_x_up_1_6_11  0.44
    RHS       lead_x_lo_1_6_11  0.8210511776651529
    RHS       lead_y_up_1_6_11  0.6600000000000001
    RHS       lead_y_lo_1_6_11  0.44
    RHS       lead_x_up_1_7_0  0.44
    RHS       lead_x_lo_1_7_0  0.88
    RHS       lead_y_up_1_7_0  0.44
    RHS       lead_y_lo_1_7_0  0.44
    RHS       lead_x_up_1_7_1  0.44
    RHS       lead_x_lo_1_7_1  0.821051177665153
    RHS       lead_y_up_1_7_1  0.44
    RHS       lead_y_lo_1_7_1  0.6599999999999999
    RHS       lead_x_up_1_7_2  0.44
    RHS       lead_x_lo_1_7_2  0.66
    RHS       lead_y_up_1_7_2  0.44
    RHS       lead_y_lo_1_7_2  0.821051177665153
    RHS       lead_x_up_1_7_3  0.44
    RHS       lead_x_lo_1_7_3  0.44
    RHS       lead_y_up_1_7_3  0.44
    RHS       lead_y_lo_1_7_3  0.88
    RHS       lead_x_up_1_7_4  0.6599999999999999
    RHS       lead_x_lo_1_7_4  0.44
    RHS       lead_y_up_1_7_4  0.44
    RHS       lead_y_lo_1_7_4  0.821051177665153
    RHS       lead_x_up_1_7_5  0.821051177665153
    RHS       lead_x_lo_1_7_5  0.44
    RHS       lead_y_up_1_7_5  0.44
    RHS       lead_y_lo_1_7_5  0.6599999999999999
    RHS       lead_x_up_1_7_6  0.88
    RHS       lead_x_lo_1_7_6  0.44
    RHS       lead_y_up_1_7_6  0.44
    RHS       lead_y_lo_1_7_6  0.44
    RHS       lead_x_up_1_7_7  0.821051177665153
    RHS       lead_x_lo_1_7_7  0.44
    RHS       lead_y_up_1_7_7  0.6599999999999999
    RHS       lead_y_lo_1_7_7  0.44
    RHS       lead_x_up_1_7_8  0.6600000000000001
    RHS       lead_x_lo_1_7_8  0.44
    RHS       lead_y_up_1_7_8  0.8210511776651529
    RHS       lead_y_lo_1_7_8  0.44
    RHS       lead_x_up_1_7_9  0.44
    RHS       lead_x_lo_1_7_9  0.44
    RHS       lead_y_up_1_7_9  0.88
    RHS       lead_y_lo_1_7_9  0.44
    RHS       lead_x_up_1_7_10  0.44
    RHS       lead_x_lo_1_7_10  0.66
    RHS       lead_y_up_1_7_10  0.821051177665153
    RHS       lead_y_lo_1_7_10  0.44
    RHS       lead_x_up_1_7_11  0.44
    RHS       lead_x_lo_1_7_11  0.8210511776651529
    RHS       lead_y_up_1_7_11  0.6600000000000001
    RHS       lead_y_lo_1_7_11  0.44
    RHS       lead_x_up_1_8_0  0.44
    RHS       lead_x_lo_1_8_0  0.88
    RHS       lead_y_up_1_8_0  0.44
    RHS       lead_y_lo_1_8_0  0.44
    RHS       lead_x_up_1_8_1  0.44
    RHS       lead_x_lo_1_8_1  0.821051177665153
    RHS       lead_y_up_1_8_1  0.44
    RHS       lead_y_lo_1_8_1  0.6599999999999999
    RHS       lead_x_up_1_8_2  0.44
    RHS       lead_x_lo_1_8_2  0.66
    RHS       lead_y_up_1_8_2  0.44
    RHS       lead_y_lo_1_8_2  0.821051177665153
    RHS       lead_x_up_1_8_3  0.44
    RHS       lead_x_lo_1_8_3  0.44
    RHS       lead_y_up_1_8_3  0.44
    RHS       lead_y_lo_1_8_3  0.88
    RHS       lead_x_up_1_8_4  0.6599999999999999
    RHS       lead_x_lo_1_8_4  0.44
    RHS       lead_y_up_1_8_4  0.44
    RHS       lead_y_lo_1_8_4  0.821051177665153
    RHS       lead_x_up_1_8_5  0.821051177665153
    RHS       lead_x_lo_1_8_5  0.44
    RHS       lead_y_up_1_8_5  0.44
    RHS       lead_y_lo_1_8_5  0.6599999999999999
    RHS       lead_x_up_1_8_6  0.88
    RHS       lead_x_lo_1_8_6  0.44
    RHS       lead_y_up_1_8_6  0.44
    RHS       lead_y_lo_1_8_6  0.44
    RHS       lead_x_up_1_8_7  0.821051177665153
    RHS       lead_x_lo_1_8_7  0.44
    RHS       lead_y_up_1_8_7  0.6599999999999999
    RHS       lead_y_lo_1_8_7  0.44
    RHS       lead_x_up_1_8_8  0.6600000000000001
    RHS       lead_x_lo_1_8_8  0.44
    RHS       lead_y_up_1_8_8  0.8210511776651529
    RHS       lead_y_lo_1_8_8  0.44
    RHS       lead_x_up_1_8_9  0.44
    RHS       lead_x_lo_1_8_9  0.44
    RHS       lead_y_up_1_8_9  0.88
    RHS       lead_y_lo_1_8_9  0.44
    RHS       lead_x_up_1_8_10  0.44
    RHS       lead_x_lo_1_8_10  0.66
    RHS       lead_y_up_1_8_10  0.821051177665153
    RHS       lead_y_lo_1_8_10  0.44
    RHS       lead_x_up_1_8_11  0.44
    RHS       lead_x_lo_1_8_11  0.8210511776651529
    RHS       lead_y_up_1_8_11  0.6600000000000001
    RHS       lead_y_lo_1_8_11  0.44
    RHS       lead_x_up_1_9_0  0.44
    RHS       lead_x_lo_1_9_0  0.88
    RHS       lead_y_up_1_9_0  0.44
    RHS       lead_y_lo_1_9_0  0.44
    RHS       lead_x_up_1_9_1  0.44
    RHS       lead_x_lo_1_9_1  0.821051177665153
    RHS       lead_y_up_1_9_1  0.44
    RHS       lead_y_lo_1_9_1  0.6599999999999999
    RHS       lead_x_up_1_9_2  0.44
    RHS       lead_x_lo_1_9_2  0.66
    RHS       lead_y_up_1_9_2  0.44
    RHS       lead_y_lo_1_9_2  0.821051177665153
    RHS       lead_x_up_1_9_3  0.44
    RHS       lead_x_lo_1_9_3  0.44
    RHS       lead_y_up_1_9_3  0.44
    RHS       lead_y_lo_1_9_3  0.88
    RHS       lead_x_up_1_9_4  0.6599999999999999
    RHS       lead_x_lo_1_9_4  0.44
    RHS       lead_y_up_1_9_4  0.44
    RHS       lead_y_lo_1_9_4  0.821051177665153
    RHS       lead_x_up_1_9_5  0.821051177665153
    RHS       lead_x_lo_1_9_5  0.44
    RHS       lead_y_up_1_9_5  0.44
    RHS       lead_y_lo_1_9_5  0.6599999999999999
    RHS       lead_x_up_1_9_6  0.88
    RHS       lead_x_lo_1_9_6  0.44
    RHS       lead_y_up_1_9_6  0.44
    RHS       lead_y_lo_1_9_6  0.44
    RHS       lead_x_up_1_9_7  0.821051177665153
    RHS       lead_x_lo_1_9_7  0.44
    RHS       lead_y_up_1_9_7  0.6599999999999999
    RHS       lead_y_lo_1_9_7  0.44
    RHS       lead_x_up_1_9_8  0.6600000000000001
    RHS       lead_x_lo_1_9_8  0.44
    RHS       lead_y_up_1_9_8  0.8210511776651529
    RHS       lead_y_lo_1_9_8  0.44
    RHS       lead_x_up_1_9_9  0.44
    RHS       lead_x_lo_1_9_9  0.44
    RHS       lead_y_up_1_9_9  0.88
    RHS       lead_y_lo_1_9_9  0.44
    RHS       lead_x_up_1_9_10  0.44
    RHS       lead_x_lo_1_9_10  0.66
    RHS       lead_y_up_1_9_10  0.821051177665153
    RHS       lead_y_lo_1_9_10  0.44
    RHS       lead_x_up_1_9_11  0.44
    RHS       lead_x_lo_1_9_11  0.8210511776651529
    RHS       lead_y_up_1_9_11  0.6600000000000001
    RHS       lead_y_lo_1_9_11  0.44
    RHS       lead_x_up_1_10_0  0.44
    RHS       lead_x_lo_1_10_0  0.88
    RHS       lead_y_up_1_10_0  0.44
    RHS       lead_y_lo_1_10_0  0.44
    RHS       lead_x_up_1_10_1  0.44
    RHS       lead_x_lo_1_10_1  0.821051177665153
    RHS       lead_y_up_1_10_1  0.44
    RHS       lead_y_lo_1_10_1  0.6599999999999999
    RHS       lead_x_up_1_10_2  0.44
    RHS       lead_x_lo_1_10_2  0.66
    RHS       lead_y_up_1_10_2  0.44
    RHS       lead_y_lo_1_10_2  0.821051177665153
    RHS       lead_x_up_1_10_3  0.44
    RHS       lead_x_lo_1_10_3  0.44
    RHS       lead_y_up_1_10_3  0.44
    RHS       lead_y_lo_1_10_3  0.88
    RHS       lead_x_up_1_10_4  0.6599999999999999
    RHS       lead_x_lo_1_10_4  0.44
    RHS       lead_y_up_1_10_4  0.44
    RHS       lead_y_lo_1_10_4  0.821051177665153
    RHS       lead_x_up_1_10_5  0.821051177665153
    RHS       lead_x_lo_1_10_5  0.44
    RHS       lead_y_up_1_10_5  0.44
    RHS       lead_y_lo_1_10_5  0.6599999999999999
    RHS       lead_x_up_1_10_6  0.88
    RHS       lead_x_lo_1_10_6  0.44
    RHS       lead_y_up_1_10_6  0.44
    RHS       lead_y_lo_1_10_6  0.44
    RHS       lead_x_up_1_10_7  0.821051177665153
    RHS       lead_x_lo_1_10_7  0.44
    RHS       lead_y_up_1_10_7  0.6599999999999999
    RHS       lead_y_lo_1_10_7  0.44
    RHS       lead_x_up_1_10_8  0.6600000000000001
    RHS       lead_x_lo_1_10_8  0.44
    RHS       lead_y_up_1_10_8  0.8210511776651529
    RHS       lead_y_lo_1_10_8  0.44
    RHS       lead_x_up_1_10_9  0.44
    RHS       lead_x_lo_1_10_9  0.44
    RHS       lead_y_up_1_10_9  0.88
    RHS       lead_y_lo_1_10_9  0.44
    RHS       lead_x_up_1_10_10  0.44
    RHS       lead_x_lo_1_10_10  0.66
    RHS       lead_y_up_1_10_10  0.821051177665153
    RHS       lead_y_lo_1_10_10  0.44
    RHS       lead_x_up_1_10_11  0.44
    RHS       lead_x_lo_1_10_11  0.8210511776651529
    RHS       lead_y_up_1_10_11  0.6600000000000001
    RHS       lead_y_lo_1_10_11  0.44
    RHS       lead_x_up_1_11_0  0.44
    RHS       lead_x_lo_1_11_0  0.88
    RHS       lead_y_up_1_11_0  0.44
    RHS       lead_y_lo_1_11_0  0.44
    RHS       lead_x_up_1_11_1  0.44
    RHS       lead_x_lo_1_11_1  0.821051177665153
    RHS       lead_y_up_1_11_1  0.44
    RHS       lead_y_lo_1_11_1  0.6599999999999999
    RHS       lead_x_up_1_11_2  0.44
    RHS       lead_x_lo_1_11_2  0.66
    RHS       lead_y_up_1_11_2  0.44
    RHS       lead_y_lo_1_11_2  0.821051177665153
    RHS       lead_x_up_1_11_3  0.44
    RHS       lead_x_lo_1_11_3  0.44
    RHS       lead_y_up_1_11_3  0.44
    RHS       lead_y_lo_1_11_3  0.88
    RHS       lead_x_up_1_11_4  0.6599999999999999
    RHS       lead_x_lo_1_11_4  0.44
    RHS       lead_y_up_1_11_4  0.44
    RHS       lead_y_lo_1_11_4  0.821051177665153
    RHS       lead_x_up_1_11_5  0.821051177665153
    RHS       lead_x_lo_1_11_5  0.44
    RHS       lead_y_up_1_11_5  0.44
    RHS       lead_y_lo_1_11_5  0.6599999999999999
    RHS       lead_x_up_1_11_6  0.88
    RHS       lead_x_lo_1_11_6  0.44
    RHS       lead_y_up_1_11_6  0.44
    RHS       lead_y_lo_1_11_6  0.44
    RHS       lead_x_up_1_11_7  0.821051177665153
    RHS       lead_x_lo_1_11_7  0.44
    RHS       lead_y_up_1_11_7  0.6599999999999999
    RHS       lead_y_lo_1_11_7  0.44
    RHS       lead_x_up_1_11_8  0.6600000000000001
    RHS       lead_x_lo_1_11_8  0.44
    RHS       lead_y_up_1_11_8  0.8210511776651529
    RHS       lead_y_lo_1_11_8  0.44
    RHS       lead_x_up_1_11_9  0.44
    RHS       lead_x_lo_1_11_9  0.44
    RHS       lead_y_up_1_11_9  0.88
    RHS       lead_y_lo_1_11_9  0.44
    RHS       lead_x_up_1_11_10  0.44
    RHS       lead_x_lo_1_11_10  0.66
    RHS       lead_y_up_1_11_10  0.821051177665153
    RHS       lead_y_lo_1_11_10  0.44
    RHS       lead_x_up_1_11_11  0.44
    RHS       lead_x_lo_1_11_11  0.8210511776651529
    RHS       lead_y_up_1_11_11  0.6600000000000001
    RHS       lead_y_lo_1_11_11  0.44
    RHS       indeg_1_0  1
    RHS       outdeg_0_0  1
    RHS       indeg_1_1  1
    RHS       outdeg_0_1  1
    RHS       indeg_1_2  1
    RHS       outdeg_0_2  1
    RHS       indeg_1_3  1
    RHS       outdeg_0_3  1
    RHS       indeg_1_4  1
    RHS       outdeg_0_4  1
    RHS       indeg_1_5  1
    RHS       outdeg_0_5  1
    RHS       indeg_1_6  1
    RHS       outdeg_0_6  1
    RHS       indeg_1_7  1
    RHS       outdeg_0_7  1
    RHS       indeg_1_8  1
    RHS       outdeg_0_8  1
    RHS       indeg_1_9  1
    RHS       outdeg_0_9  1
    RHS       indeg_1_10  1
    RHS       outdeg_0_10  1
    RHS       indeg_1_11  1
    RHS       outdeg_0_11  1
    RHS       indeg_1_12  1
    RHS       outdeg_0_12  1
    RHS       cone_0_1_1_0_0  5.704872141718257
    RHS       cone_0_1_1_0_5  3.487847108030093
    RHS       cone_0_1_1_1_0  4.162000000000001
    RHS       cone_0_1_1_1_5  4.4980772224751435
    RHS       cone_0_1_1_2_0  5.224872141718258
    RHS       cone_0_1_1_2_5  4.362
    RHS       cone_0_1_1_3_0  4.946692834842083
    RHS       cone_0_1_1_3_5  5.778077222475146
    RHS       cone_0_1_1_4_0  3.4019999999999992
    RHS       cone_0_1_1_4_5  5.704872141718259
    RHS       cone_0_1_1_5_0  3.666692834842083
    RHS       cone_0_1_1_5_5  4.162000000000001
    RHS       cone_0_1_1_6_0  3.0078471080300924
    RHS       cone_0_1_1_6_4  2.779201502198268
    RHS       cone_0_1_1_6_5  5.224872141718258
    RHS       cone_0_1_1_7_0  1.6019999999999996
    RHS       cone_0_1_1_7_2  2.7792015021982652
    RHS       cone_0_1_1_7_3  3.1297614767920034
    RHS       cone_0_1_1_7_4  3.0928430945354997
    RHS       cone_0_1_1_7_5  4.946692834842085
    RHS       cone_0_1_1_8_0  3.487847108030093
    RHS       cone_0_1_1_8_1  3.1297614767920034
    RHS       cone_0_1_1_8_2  3.0928430945354988
    RHS       cone_0_1_1_8_3  2.6709622821690293
    RHS       cone_0_1_1_8_5  3.4019999999999992
    RHS       cone_0_1_1_9_0  4.498077222475144
    RHS       cone_0_1_1_9_1  2.670962282169029
    RHS       cone_0_1_1_9_5  3.6666928348420833
    RHS       cone_0_1_1_10_0  4.362
    RHS       cone_0_1_1_10_5  3.007847108030095
    RHS       cone_0_1_1_11_0  5.778077222475145
    RHS       cone_0_1_1_11_5  1.6019999999999996
    RHS       cone_0_1_2_0_0  5.704872141718257
    RHS       cone_0_1_2_0_5  3.487847108030093
    RHS       cone_0_1_2_1_0  4.162000000000001
    RHS       cone_0_1_2_1_5  4.4980772224751435
    RHS       cone_0_1_2_2_0  5.224872141718258
    RHS       cone_0_1_2_2_5  4.362
    RHS       cone_0_1_2_3_0  4.946692834842083
    RHS       cone_0_1_2_3_5  5.778077222475146
    RHS       cone_0_1_2_4_0  3.4019999999999992
    RHS       cone_0_1_2_4_5  5.704872141718259
    RHS       cone_0_1_2_5_0  3.666692834842083
    RHS       cone_0_1_2_5_5  4.162000000000001
    RHS       cone_0_1_2_6_0  3.0078471080300924
    RHS       cone_0_1_2_6_4  2.779201502198268
    RHS       cone_0_1_2_6_5  5.224872141718258
    RHS       cone_0_1_2_7_0  1.6019999999999996
    RHS       cone_0_1_2_7_2  2.7792015021982652
    RHS       cone_0_1_2_7_3  3.1297614767920034
    RHS       cone_0_1_2_7_4  3.0928430945354997
    RHS       cone_0_1_2_7_5  4.946692834842085
    RHS       cone_0_1_2_8_0  3.487847108030093
    RHS       cone_0_1_2_8_1  3.1297614767920034
    RHS       cone_0_1_2_8_2  3.0928430945354988
    RHS       cone_0_1_2_8_3  2.6709622821690293
    RHS       cone_0_1_2_8_5  3.4019999999999992
    RHS       cone_0_1_2_9_0  4.498077222475144
    RHS       cone_0_1_2_9_1  2.670962282169029
    RHS       cone_0_1_2_9_5  3.6666928348420833
    RHS       cone_0_1_2_10_0  4.362
    RHS       cone_0_1_2_10_5  3.007847108030095
    RHS       cone_0_1_2_11_0  5.778077222475145
    RHS       cone_0_1_2_11_5  1.6019999999999996
    RHS       cone_0_1_3_0_0  5.704872141718257
    RHS       cone_0_1_3_0_5  3.487847108030093
    RHS       cone_0_1_3_1_0  4.162000000000001
    RHS       cone_0_1_3_1_5  4.4980772224751435
    RHS       cone_0_1_3_2_0  5.224872141718258
    RHS       cone_0_1_3_2_5  4.362
    RHS       cone_0_1_3_3_0  4.946692834842083
    RHS       cone_0_1_3_3_5  5.778077222475146
    RHS       cone_0_1_3_4_0  3.4019999999999992
    RHS       cone_0_1_3_4_5  5.704872141718259
    RHS       cone_0_1_3_5_0  3.666692834842083
    RHS       cone_0_1_3_5_5  4.162000000000001
    RHS       cone_0_1_3_6_0  3.0078471080300924
    RHS       cone_0_1_3_6_4  2.779201502198268
    RHS       cone_0_1_3_6_5  5.224872141718258
    RHS       cone_0_1_3_7_0  1.6019999999999996
    RHS       cone_0_1_3_7_2  2.7792015021982652
    RHS       cone_0_1_3_7_3  3.1297614767920034
    RHS       cone_0_1_3_7_4  3.0928430945354997
    RHS       cone_0_1_3_7_5  4.946692834842085
    RHS       cone_0_1_3_8_0  3.487847108030093
    RHS       cone_0_1_3_8_1  3.1297614767920034
    RHS       cone_0_1_3_8_2  3.0928430945354988
    RHS       cone_0_1_3_8_3  2.6709622821690293
    RHS       cone_0_1_3_8_5  3.4019999999999992
    RHS       cone_0_1_3_9_0  4.498077222475144
    RHS       cone_0_1_3_9_1  2.670962282169029
    RHS       cone_0_1_3_9_5  3.6666928348420833
    RHS       cone_0_1_3_10_0  4.362
    RHS       cone_0_1_3_10_5  3.007847108030095
    RHS       cone_0_1_3_11_0  5.778077222475145
    RHS       cone_0_1_3_11_5  1.6019999999999996
    RHS       cone_0_1_4_0_0  5.704872141718257
    RHS       cone_0_1_4_0_5  3.487847108030093
    RHS       cone_0_1_4_1_0  4.162000000000001
    RHS       cone_0_1_4_1_5  4.4980772224751435
    RHS       cone_0_1_4_2_0  5.224872141718258
    RHS       cone_0_1_4_2_5  4.362
    RHS       cone_0_1_4_3_0  4.946692834842083
    RHS       cone_0_1_4_3_5  5.778077222475146
    RHS       cone_0_1_4_4_0  3.4019999999999992
    RHS       cone_0_1_4_4_5  5.704872141718259
    RHS       cone_0_1_4_5_0  3.666692834842083
    RHS       cone_0_1_4_5_5  4.162000000000001
    RHS       cone_0_1_4_6_0  3.0078471080300924
    RHS       cone_0_1_4_6_4  2.779201502198268
    RHS       cone_0_1_4_6_5  5.224872141718258
    RHS       cone_0_1_4_7_0  1.6019999999999996
    RHS       cone_0_1_4_7_2  2.7792015021982652
    RHS       cone_0_1_4_7_3  3.1297614767920034
    RHS       cone_0_1_4_7_4  3.0928430945354997
    RHS       cone_0_1_4_7_5  4.946692834842085
    RHS       cone_0_1_4_8_0  3.487847108030093
    RHS       cone_0_1_4_8_1  3.1297614767920034
    RHS       cone_0_1_4_8_2  3.0928430945354988
    RHS       cone_0_1_4_8_3  2.6709622821690293
    RHS       cone_0_1_4_8_5  3.4019999999999992
    RHS       cone_0_1_4_9_0  4.498077222475144
    RHS       cone_0_1_4_9_1  2.670962282169029
    RHS       cone_0_1_4_9_5  3.6666928348420833
    RHS       cone_0_1_4_10_0  4.362
    RHS       cone_0_1_4_10_5  3.007847108030095
    RHS       cone_0_1_4_11_0  5.778077222475145
    RHS       cone_0_1_4_11_5  1.6019999999999996
    RHS       cone_0_1_5_0_0  5.704872141718257
    RHS       cone_0_1_5_0_5  3.487847108030093
    RHS       cone_0_1_5_1_0  4.162000000000001
    RHS       cone_0_1_5_1_5  4.4980772224751435
    RHS       cone_0_1_5_2_0  5.224872141718258
    RHS       cone_0_1_5_2_5  4.362
    RHS       cone_0_1_5_3_0  4.946692834842083
    RHS       cone_0_1_5_3_5  5.778077222475146
    RHS       cone_0_1_5_4_0  3.4019999999999992
    RHS       cone_0_1_5_4_5  5.704872141718259
    RHS       cone_0_1_5_5_0  3.666692834842083
    RHS       cone_0_1_5_5_5  4.162000000000001
    RHS       cone_0_1_5_6_0  3.0078471080300924
    RHS       cone_0_1_5_6_4  2.779201502198268
    RHS       cone_0_1_5_6_5  5.224872141718258
    RHS       cone_0_1_5_7_0  1.6019999999999996
    RHS       cone_0_1_5_7_2  2.7792015021982652
    RHS       cone_0_1_5_7_3  3.1297614767920034
    RHS       cone_0_1_5_7_4  3.0928430945354997
    RHS       cone_0_1_5_7_5  4.946692834842085
    RHS       cone_0_1_5_8_0  3.487847108030093
    RHS       cone_0_1_5_8_1  3.1297614767920034
    RHS       cone_0_1_5_8_2  3.0928430945354988
    RHS       cone_0_1_5_8_3  2.6709622821690293
    RHS       cone_0_1_5_8_5  3.4019999999999992
    RHS       cone_0_1_5_9_0  4.498077222475144
    RHS       cone_0_1_5_9_1  2.670962282169029
    RHS       cone_0_1_5_9_5  3.6666928348420833
    RHS       cone_0_1_5_10_0  4.362
    RHS       cone_0_1_5_10_5  3.007847108030095
    RHS       cone_0_1_5_11_0  5.778077222475145
    RHS       cone_0_1_5_11_5  1.6019999999999996
    RHS       cone_0_1_6_0_0  5.704872141718257
    RHS       cone_0_1_6_0_5  3.487847108030093
    RHS       cone_0_1_6_1_0  4.162000000000001
    RHS       cone_0_1_6_1_5  4.4980772224751435
    RHS       cone_0_1_6_2_0  5.224872141718258
    RHS       cone_0_1_6_2_5  4.362
    RHS       cone_0_1_6_3_0  4.946692834842083
    RHS       cone_0_1_6_3_5  5.778077222475146
    RHS       cone_0_1_6_4_0  3.4019999999999992
    RHS       cone_0_1_6_4_5  5.704872141718259
    RHS       cone_0_1_6_5_0  3.666692834842083
    RHS       cone_0_1_6_5_5  4.162000000000001
    RHS       cone_0_1_6_6_0  3.0078471080300924
    RHS       cone_0_1_6_6_4  2.779201502198268
    RHS       cone_0_1_6_6_5  5.224872141718258
    RHS       cone_0_1_6_7_0  1.6019999999999996
    RHS       cone_0_1_6_7_2  2.7792015021982652
    RHS       cone_0_1_6_7_3  3.1297614767920034
    RHS       cone_0_1_6_7_4  3.0928430945354997
    RHS       cone_0_1_6_7_5  4.946692834842085
    RHS       cone_0_1_6_8_0  3.487847108030093
    RHS       cone_0_1_6_8_1  3.1297614767920034
    RHS       cone_0_1_6_8_2  3.0928430945354988
    RHS       cone_0_1_6_8_3  2.6709622821690293
    RHS       cone_0_1_6_8_5  3.4019999999999992
    RHS       cone_0_1_6_9_0  4.498077222475144
    RHS       cone_0_1_6_9_1  2.670962282169029
    RHS       cone_0_1_6_9_5  3.6666928348420833
    RHS       cone_0_1_6_10_0  4.362
    RHS       cone_0_1_6_10_5  3.007847108030095
    RHS       cone_0_1_6_11_0  5.778077222475145
    RHS       cone_0_1_6_11_5  1.6019999999999996
    RHS       cone_0_1_7_0_0  5.704872141718257
    RHS       cone_0_1_7_0_5  3.487847108030093
    RHS       cone_0_1_7_1_0  4.162000000000001
    RHS       cone_0_1_7_1_5  4.4980772224751435
    RHS       cone_0_1_7_2_0  5.224872141718258
    RHS       cone_0_1_7_2_5  4.362
    RHS       cone_0_1_7_3_0  4.946692834842083
    RHS       cone_0_1_7_3_5  5.778077222475146
    RHS       cone_0_1_7_4_0  3.4019999999999992
    RHS       cone_0_1_7_4_5  5.704872141718259
    RHS       cone_0_1_7_5_0  3.666692834842083
    RHS       cone_0_1_7_5_5  4.162000000000001
    RHS       cone_0_1_7_6_0  3.0078471080300924
    RHS       cone_0_1_7_6_4  2.779201502198268
    RHS       cone_0_1_7_6_5  5.224872141718258
    RHS       cone_0_1_7_7_0  1.6019999999999996
    RHS       cone_0_1_7_7_2  2.7792015021982652
    RHS       cone_0_1_7_7_3  3.1297614767920034
    RHS       cone_0_1_7_7_4  3.0928430945354997
    RHS       cone_0_1_7_7_5  4.946692834842085
    RHS       cone_0_1_7_8_0  3.487847108030093
    RHS       cone_0_1_7_8_1  3.1297614767920034
    RHS       cone_0_1_7_8_2  3.0928430945354988
    RHS       cone_0_1_7_8_3  2.6709622821690293
    RHS       cone_0_1_7_8_5  3.4019999999999992
    RHS       cone_0_1_7_9_0  4.498077222475144
    RHS       cone_0_1_7_9_1  2.670962282169029
    RHS       cone_0_1_7_9_5  3.6666928348420833
    RHS       cone_0_1_7_10_0  4.362
    RHS       cone_0_1_7_10_5  3.007847108030095
    RHS       cone_0_1_7_11_0  5.778077222475145
    RHS       cone_0_1_7_11_5  1.6019999999999996
    RHS       cone_0_1_8_0_0  5.704872141718257
    RHS       cone_0_1_8_0_5  3.487847108030093
    RHS       cone_0_1_8_1_0  4.162000000000001
    RHS       cone_0_1_8_1_5  4.4980772224751435
    RHS       cone_0_1_8_2_0  5.224872141718258
    RHS       cone_0_1_8_2_5  4.362
    RHS       cone_0_1_8_3_0  4.946692834842083
    RHS       cone_0_1_8_3_5  5.778077222475146
    RHS       cone_0_1_8_4_0  3.4019999999999992
    RHS       cone_0_1_8_4_5  5.704872141718259
    RHS       cone_0_1_8_5_0  3.666692834842083
    RHS       cone_0_1_8_5_5  4.162000000000001
    RHS       cone_0_1_8_6_0  3.0078471080300924
    RHS       cone_0_1_8_6_4  2.779201502198268
    RHS       cone_0_1_8_6_5  5.224872141718258
    RHS       cone_0_1_8_7_0  1.6019999999999996
    RHS       cone_0_1_8_7_2  2.7792015021982652
    RHS       cone_0_1_8_7_3  3.1297614767920034
    RHS       cone_0_1_8_7_4  3.0928430945354997
    RHS       cone_0_1_8_7_5  4.946692834842085
    RHS       cone_0_1_8_8_0  3.487847108030093
    RHS       cone_0_1_8_8_1  3.1297614767920034
    RHS       cone_0_1_8_8_2  3.0928430945354988
    RHS       cone_0_1_8_8_3  2.6709622821690293
    RHS       cone_0_1_8_8_5  3.4019999999999992
    RHS       cone_0_1_8_9_0  4.498077222475144
    RHS       cone_0_1_8_9_1  2.670962282169029
    RHS       cone_0_1_8_9_5  3.6666928348420833
    RHS       cone_0_1_8_10_0  4.362
    RHS       cone_0_1_8_10_5  3.007847108030095
    RHS       cone_0_1_8_11_0  5.778077222475145
    RHS       cone_0_1_8_11_5  1.6019999999999996
    RHS       cone_0_1_9_0_0  5.704872141718257
    RHS       cone_0_1_9_0_5  3.487847108030093
    RHS       cone_0_1_9_1_0  4.162000000000001
    RHS       cone_0_1_9_1_5  4.4980772224751435
    RHS       cone_0_1_9_2_0  5.224872141718258
    RHS       cone_0_1_9_2_5  4.362
    RHS       cone_0_1_9_3_0  4.946692834842083
    RHS       cone_0_1_9_3_5  5.778077222475146
    RHS       cone_0_1_9_4_0  3.4019999999999992
    RHS       cone_0_1_9_4_5  5.704872141718259
    RHS       cone_0_1_9_5_0  3.666692834842083
    RHS       cone_0_1_9_5_5  4.162000000000001
    RHS       cone_0_1_9_6_0  3.0078471080300924
    RHS       cone_0_1_9_6_4  2.779201502198268
    RHS       cone_0_1_9_6_5  5.224872141718258
    RHS       cone_0_1_9_7_0  1.6019999999999996
    RHS       cone_0_1_9_7_2  2.7792015021982652
    RHS       cone_0_1_9_7_3  3.1297614767920034
    RHS       cone_0_1_9_7_4  3.0928430945354997
    RHS       cone_0_1_9_7_5  4.946692834842085
    RHS       cone_0_1_9_8_0  3.487847108030093
    RHS       cone_0_1_9_8_1  3.1297614767920034
    RHS       cone_0_1_9_8_2  3.0928430945354988
    RHS       cone_0_1_9_8_3  2.6709622821690293
    RHS       cone_0_1_9_8_5  3.4019999999999992
    RHS       cone_0_1_9_9_0  4.498077222475144
    RHS       cone_0_1_9_9_1  2.670962282169029
    RHS       cone_0_1_9_9_5  3.6666928348420833
    RHS       cone_0_1_9_10_0  4.362
    RHS       cone_0_1_9_10_5  3.007847108030095
    RHS       cone_0_1_9_11_0  5.778077222475145
    RHS       cone_0_1_9_11_5  1.6019999999999996
    RHS       cone_0_1_10_0_0  5.704872141718257
    RHS       cone_0_1_10_0_5  3.487847108030093
    RHS       cone_0_1_10_1_0  4.162000000000001
    RHS       cone_0_1_10_1_5  4.4980772224751435
    RHS       cone_0_1_10_2_0  5.224872141718258
    RHS       cone_0_1_10_2_5  4.362
    RHS       cone_0_1_10_3_0  4.946692834842083
    RHS       cone_0_1_10_3_5  5.778077222475146
    RHS       cone_0_1_10_4_0  3.4019999999999992
    RHS       cone_0_1_10_4_5  5.704872141718259
    RHS       cone_0_1_10_5_0  3.666692834842083
    RHS       cone_0_1_10_5_5  4.162000000000001
    RHS       cone_0_1_10_6_0  3.0078471080300924
    RHS       cone_0_1_10_6_4  2.779201502198268
    RHS       cone_0_1_10_6_5  5.224872141718258
    RHS       cone_0_1_10_7_0  1.6019999999999996
    RHS       cone_0_1_10_7_2  2.7792015021982652
    RHS       cone_0_1_10_7_3  3.1297614767920034
    RHS       cone_0_1_10_7_4  3.0928430945354997
    RHS       cone_0_1_10_7_5  4.946692834842085
    RHS       cone_0_1_10_8_0  3.487847108030093
    RHS       cone_0_1_10_8_1  3.1297614767920034
    RHS       cone_0_1_10_8_2  3.0928430945354988
    RHS       cone_0_1_10_8_3  2.6709622821690293
    RHS       cone_0_1_10_8_5  3.4019999999999992
    RHS       cone_0_1_10_9_0  4.498077222475144
    RHS       cone_0_1_10_9_1  2.670962282169029
    RHS       cone_0_1_10_9_5  3.6666928348420833
    RHS       cone_0_1_10_10_0  4.362
    RHS       cone_0_1_10_10_5  3.007847108030095
    RHS       cone_0_1_10_11_0  5.778077222475145
    RHS       cone_0_1_10_11_5  1.6019999999999996
    RHS       cone_0_1_11_0_0  5.704872141718257
    RHS       cone_0_1_11_0_5  3.487847108030093
    RHS       cone_0_1_11_1_0  4.162000000000001
    RHS       cone_0_1_11_1_5  4.4980772224751435
    RHS       cone_0_1_11_2_0  5.224872141718258
    RHS       cone_0_1_11_2_5  4.362
    RHS       cone_0_1_11_3_0  4.946692834842083
    RHS       cone_0_1_11_3_5  5.778077222475146
    RHS       cone_0_1_11_4_0  3.4019999999999992
    RHS       cone_0_1_11_4_5  5.704872141718259
    RHS       cone_0_1_11_5_0  3.666692834842083
    RHS       cone_0_1_11_5_5  4.162000000000001
    RHS       cone_0_1_11_6_0  3.0078471080300924
    RHS       cone_0_1_11_6_4  2.779201502198268
    RHS       cone_0_1_11_6_5  5.224872141718258
    RHS       cone_0_1_11_7_0  1.6019999999999996
    RHS       cone_0_1_11_7_2  2.7792015021982652
    RHS       cone_0_1_11_7_3  3.1297614767920034
    RHS       cone_0_1_11_7_4  3.0928430945354997
    RHS       cone_0_1_11_7_5  4.946692834842085
    RHS       cone_0_1_11_8_0  3.487847108030093
    RHS       cone_0_1_11_8_1  3.1297614767920034
    RHS       cone_0_1_11_8_2  3.0928430945354988
    RHS       cone_0_1_11_8_3  2.6709622821690293
    RHS       cone_0_1_11_8_5  3.4019999999999992
    RHS       cone_0_1_11_9_0  4.498077222475144
    RHS       cone_0_1_11_9_1  2.670962282169029
    RHS       cone_0_1_11_9_5  3.6666928348420833
    RHS       cone_0_1_11_10_0  4.362
    RHS       cone_0_1_11_10_5  3.007847108030095
    RHS       cone_0_1_11_11_0  5.778077222475145
    RHS       cone_0_1_11_11_5  1.6019999999999996
    RHS       cone_0_1_12_0_0  5.704872141718257
    RHS       cone_0_1_12_0_5  3.487847108030093
    RHS       cone_0_1_12_1_0  4.162000000000001
    RHS       cone_0_1_12_1_5  4.4980772224751435
    RHS       cone_0_1_12_2_0  5.224872141718258
    RHS       cone_0_1_12_2_5  4.362
    RHS       cone_0_1_12_3_0  4.946692834842083
    RHS       cone_0_1_12_3_5  5.778077222475146
    RHS       cone_0_1_12_4_0  3.4019999999999992
    RHS       cone_0_1_12_4_5  5.704872141718259
    RHS       cone_0_1_12_5_0  3.666692834842083
    RHS       cone_0_1_12_5_5  4.162000000000001
    RHS       cone_0_1_12_6_0  3.0078471080300924
    RHS       cone_0_1_12_6_4  2.779201502198268
    RHS       cone_0_1_12_6_5  5.224872141718258
    RHS       cone_0_1_12_7_0  1.6019999999999996
    RHS       cone_0_1_12_7_2  2.7792015021982652
    RHS       cone_0_1_12_7_3  3.1297614767920034
    RHS       cone_0_1_12_7_4  3.0928430945354997
    RHS       cone_0_1_12_7_5  4.946692834842085
    RHS       cone_0_1_12_8_0  3.487847108030093
    RHS       cone_0_1_12_8_1  3.1297614767920034
    RHS       cone_0_1_12_8_2  3.0928430945354988
    RHS       cone_0_1_12_8_3  2.6709622821690293
    RHS       cone_0_1_12_8_5  3.4019999999999992
    RHS       cone_0_1_12_9_0  4.498077222475144
    RHS       cone_0_1_12_9_1  2.670962282169029
    RHS       cone_0_1_12_9_5  3.6666928348420833
    RHS       cone_0_1_12_10_0  4.362
    RHS       cone_0_1_12_10_5  3.007847108030095
    RHS       cone_0_1_12_11_0  5.778077222475145
    RHS       cone_0_1_12_11_5  1.6019999999999996
    RHS       sweep_0_1_0_xp_2  1.5909999999999997
    RHS       sweep_0_1_0_yp_2  0.691
    RHS       sweep_any_0_1_0  1
    RHS       sweep_0_1_1_xp_0  1.5909999999999997
    RHS       sweep_0_1_1_xp_1  2.0309999999999997
    RHS       sweep_0_1_1_xp_2  1.5909999999999997
    RHS       sweep_0_1_1_xn_0  2.071
    RHS       sweep_0_1_1_xn_1  2.511
    RHS       sweep_0_1_1_xn_2  2.071
    RHS       sweep_0_1_1_yp_0  0.691
    RHS       sweep_0_1_1_yp_1  1.1309999999999998
    RHS       sweep_0_1_1_yp_2  0.691
    RHS       sweep_0_1_1_yn_0  1.971
    RHS       sweep_0_1_1_yn_1  2.411
    RHS       sweep_0_1_1_yn_2  1.971
    RHS       sweep_any_0_1_1  1
    RHS       sweep_0_1_2_xp_0  1.5909999999999997
    RHS       sweep_0_1_2_xp_1  2.0309999999999997
    RHS       sweep_0_1_2_xp_2  1.5909999999999997
    RHS       sweep_0_1_2_xn_0  2.071
    RHS       sweep_0_1_2_xn_1  2.511
    RHS       sweep_0_1_2_xn_2  2.071
    RHS       sweep_0_1_2_yp_0  0.691
    RHS       sweep_0_1_2_yp_1  1.1309999999999998
    RHS       sweep_0_1_2_yp_2  0.691
    RHS       sweep_0_1_2_yn_0  1.971
    RHS       sweep_0_1_2_yn_1  2.411
    RHS       sweep_0_1_2_yn_2  1.971
    RHS       sweep_any_0_1_2  1
    RHS       sweep_0_1_3_xp_0  1.5909999999999997
    RHS       sweep_0_1_3_xp_1  2.0309999999999997
    RHS       sweep_0_1_3_xp_2  1.5909999999999997
    RHS       sweep_0_1_3_xn_0  2.071
    RHS       sweep_0_1_3_xn_1  2.511
    RHS       sweep_0_1_3_xn_2  2.071
    RHS       sweep_0_1_3_yp_0  0.691
    RHS       sweep_0_1_3_yp_1  1.1309999999999998
    RHS       sweep_0_1_3_yp_2  0.691
    RHS       sweep_0_1_3_yn_0  1.971
    RHS       sweep_0_1_3_yn_1  2.411
    RHS       sweep_0_1_3_yn_2  1.971
    RHS       sweep_any_0_1_3  1
    RHS       sweep_0_1_4_xp_0  1.5909999999999997
    RHS       sweep_0_1_4_xp_1  2.0309999999999997
    RHS       sweep_0_1_4_xp_2  1.5909999999999997
    RHS       sweep_0_1_4_xn_0  2.071
    RHS       sweep_0_1_4_xn_1  2.511
    RHS       sweep_0_1_4_xn_2  2.071
    RHS       sweep_0_1_4_yp_0  0.691
    RHS       sweep_0_1_4_yp_1  1.1309999999999998
    RHS       sweep_0_1_4_yp_2  0.691
    RHS       sweep_0_1_4_yn_0  1.971
    RHS       sweep_0_1_4_yn_1  2.411
    RHS       sweep_0_1_4_yn_2  1.971
    RHS       sweep_any_0_1_4  1
    RHS       sweep_0_1_5_xp_0  1.5909999999999997
    RHS       sweep_0_1_5_xp_1  2.0309999999999997
    RHS       sweep_0_1_5_xp_2  1.5909999999999997
    RHS       sweep_0_1_5_xn_0  2.071
    RHS       sweep_0_1_5_xn_1  2.511
    RHS       sweep_0_1_5_xn_2  2.071
    RHS       sweep_0_1_5_yp_0  0.691
    RHS       sweep_0_1_5_yp_1  1.1309999999999998
    RHS       sweep_0_1_5_yp_2  0.691
    RHS       sweep_0_1_5_yn_0  1.971
    RHS       sweep_0_1_5_yn_1  2.411
    RHS       sweep_0_1_5_yn_2  1.971
    RHS       sweep_any_0_1_5  1
    RHS       sweep_0_1_6_xp_0  1.5909999999999997
    RHS       sweep_0_1_6_xp_1  2.0309999999999997
    RHS       sweep_0_1_6_xp_2  1.5909999999999997
    RHS       sweep_0_1_6_xn_0  2.071
    RHS       sweep_0_1_6_xn_1  2.511
    RHS       sweep_0_1_6_xn_2  2.071
    RHS       sweep_0_1_6_yp_0  0.691
    RHS       sweep_0_1_6_yp_1  1.1309999999999998
    RHS       sweep_0_1_6_yp_2  0.691
    RHS       sweep_0_1_6_yn_0  1.971
    RHS       sweep_0_1_6_yn_1  2.411
    RHS       sweep_0_1_6_yn_2  1.971
    RHS       sweep_any_0_1_6  1
    RHS       sweep_0_1_7_xp_0  1.5909999999999997
    RHS       sweep_0_1_7_xp_1  2.0309999999999997
    RHS       sweep_0_1_7_xp_2  1.5909999999999997
    RHS       sweep_0_1_7_xn_0  2.071
    RHS       sweep_0_1_7_xn_1  2.511
    RHS       sweep_0_1_7_xn_2  2.071
    RHS       sweep_0_1_7_yp_0  0.691
    RHS       sweep_0_1_7_yp_1  1.1309999999999998
    RHS       sweep_0_1_7_yp_2  0.691
    RHS       sweep_0_1_7_yn_0  1.971
    RHS       sweep_0_1_7_yn_1  2.411
    RHS       sweep_0_1_7_yn_2  1.971
    RHS       sweep_any_0_1_7  1
    RHS       sweep_0_1_8_xp_0  1.5909999999999997
    RHS       sweep_0_1_8_xp_1  2.0309999999999997
    RHS       sweep_0_1_8_xp_2  1.5909999999999997
    RHS       sweep_0_1_8_xn_0  2.071
    RHS       sweep_0_1_8_xn_1  2.511
    RHS       sweep_0_1_8_xn_2  2.071
    RHS       sweep_0_1_8_yp_0  0.691
    RHS       sweep_0_1_8_yp_1  1.1309999999999998
    RHS       sweep_0_1_8_yp_2  0.691
    RHS       sweep_0_1_8_yn_0  1.971
    RHS       sweep_0_1_8_yn_1  2.411
    RHS       sweep_0_1_8_yn_2  1.971
    RHS       sweep_any_0_1_8  1
    RHS       sweep_0_1_9_xp_0  1.5909999999999997
    RHS       sweep_0_1_9_xp_1  2.0309999999999997
    RHS       sweep_0_1_9_xp_2  1.5909999999999997
    RHS       sweep_0_1_9_xn_0  2.071
    RHS       sweep_0_1_9_xn_1  2.511
    RHS       sweep_0_1_9_xn_2  2.071
    RHS       sweep_0_1_9_yp_0  0.691
    RHS       sweep_0_1_9_yp_1  1.1309999999999998
    RHS       sweep_0_1_9_yp_2  0.691
    RHS       sweep_0_1_9_yn_0  1.971
    RHS       sweep_0_1_9_yn_1  2.411
    RHS       sweep_0_1_9_yn_2  1.971
    RHS       sweep_any_0_1_9  1
    RHS       sweep_0_1_10_xp_0  1.5909999999999997
    RHS       sweep_0_1_10_xp_1  2.0309999999999997
    RHS       sweep_0_1_10_xp_2  1.5909999999999997
    RHS       sweep_0_1_10_xn_0  2.071
    RHS       sweep_0_1_10_xn_1  2.511
    RHS       sweep_0_1_10_xn_2  2.071
    RHS       sweep_0_1_10_yp_0  0.691
    RHS       sweep_0_1_10_yp_1  1.1309999999999998
    RHS       sweep_0_1_10_yp_2  0.691
    RHS       sweep_0_1_10_yn_0  1.971
    RHS       sweep_0_1_10_yn_1  2.411
    RHS       sweep_0_1_10_yn_2  1.971
    RHS       sweep_any_0_1_10  1
    RHS       sweep_0_1_11_xp_0  1.5909999999999997
    RHS       sweep_0_1_11_xp_1  2.0309999999999997
    RHS       sweep_0_1_11_xp_2  1.5909999999999997
    RHS       sweep_0_1_11_xn_0  2.071
    RHS       sweep_0_1_11_xn_1  2.511
    RHS       sweep_0_1_11_xn_2  2.071
    RHS       sweep_0_1_11_yp_0  0.691
    RHS       sweep_0_1_11_yp_1  1.1309999999999998
    RHS       sweep_0_1_11_yp_2  0.691
    RHS       sweep_0_1_11_yn_0  1.971
    RHS       sweep_0_1_11_yn_1  2.411
    RHS       sweep_0_1_11_yn_2  1.971
    RHS       sweep_any_0_1_11  1
    RHS       target_0_1_0  -0.16899999999999993
    RHS       target_0_1_1  3.831
    RHS       target_0_1_2  2.831
    RHS       target_0_1_3  -0.16900000000000004
    RHS       target_0_2_0  -0.16899999999999993
    RHS       target_0_2_1  3.831
    RHS       target_0_2_2  2.831
    RHS       target_0_2_3  -0.16900000000000004
    RHS       target_0_3_0  -0.16899999999999993
    RHS       target_0_3_1  3.831
    RHS       target_0_3_2  2.831
    RHS       target_0_3_3  -0.16900000000000004
    RHS       target_0_4_0  -0.16899999999999993
    RHS       target_0_4_1  3.831
    RHS       target_0_4_2  2.831
    RHS       target_0_4_3  -0.16900000000000004
    RHS       target_0_5_0  -0.16899999999999993
    RHS       target_0_5_1  3.831
    RHS       target_0_5_2  2.831
    RHS       target_0_5_3  -0.16900000000000004
    RHS       target_0_6_0  -0.16899999999999993
    RHS       target_0_6_1  3.831
    RHS       target_0_6_2  2.831
    RHS       target_0_6_3  -0.16900000000000004
    RHS       target_0_7_0  -0.16899999999999993
    RHS       target_0_7_1  3.831
    RHS       target_0_7_2  2.831
    RHS       target_0_7_3  -0.16900000000000004
    RHS       target_0_8_0  -0.16899999999999993
    RHS       target_0_8_1  3.831
    RHS       target_0_8_2  2.831
    RHS       target_0_8_3  -0.16900000000000004
    RHS       target_0_9_0  -0.16899999999999993
    RHS       target_0_9_1  3.831
    RHS       target_0_9_2  2.831
    RHS       target_0_9_3  -0.16900000000000004
    RHS       target_0_10_0  -0.16899999999999993
    RHS       target_0_10_1  3.831
    RHS       target_0_10_2  2.831
    RHS       target_0_10_3  -0.16900000000000004
    RHS       target_0_11_0  -0.16899999999999993
    RHS       target_0_11_1  3.831
    RHS       target_0_11_2  2.831
    RHS       target_0_11_3  -0.16900000000000004
    RHS       target_0_12_0  -0.16899999999999993
    RHS       target_0_12_1  3.831
    RHS       target_0_12_2  2.831
    RHS       target_0_12_3  -0.16900000000000004
    RHS       target_once_0  1
    RHS       target_1_2_0  -0.16899999999999993
    RHS       target_1_2_1  3.831
    RHS       target_1_2_2  2.831
    RHS       target_1_2_3  -0.16900000000000004
    RHS       target_1_3_0  -0.16899999999999993
    RHS       target_1_3_1  3.831
    RHS       target_1_3_2  2.831
    RHS       target_1_3_3  -0.16900000000000004
    RHS       target_1_4_0  -0.16899999999999993
    RHS       target_1_4_1  3.831
    RHS       target_1_4_2  2.831
    RHS       target_1_4_3  -0.16900000000000004
    RHS       target_1_5_0  -0.16899999999999993
    RHS       target_1_5_1  3.831
    RHS       target_1_5_2  2.831
    RHS       target_1_5_3  -0.16900000000000004
    RHS       target_1_6_0  -0.16899999999999993
    RHS       target_1_6_1  3.831
    RHS       target_1_6_2  2.831
    RHS       target_1_6_3  -0.16900000000000004
    RHS       target_1_7_0  -0.16899999999999993
    RHS       target_1_7_1  3.831
    RHS       target_1_7_2  2.831
    RHS       target_1_7_3  -0.16900000000000004
    RHS       target_1_8_0  -0.16899999999999993
    RHS       target_1_8_1  3.831
    RHS       target_1_8_2  2.831
    RHS       target_1_8_3  -0.16900000000000004
    RHS       target_1_9_0  -0.16899999999999993
    RHS       target_1_9_1  3.831
    RHS       target_1_9_2  2.831
    RHS       target_1_9_3  -0.16900000000000004
    RHS       target_1_10_0  -0.16899999999999993
    RHS       target_1_10_1  3.831
    RHS       target_1_10_2  2.831
    RHS       target_1_10_3  -0.16900000000000004
    RHS       target_1_11_0  -0.16899999999999993
    RHS       target_1_11_1  3.831
    RHS       target_1_11_2  2.831
    RHS       target_1_11_3  -0.16900000000000004
    RHS       target_1_12_0  -0.16899999999999993
    RHS       target_1_12_1  3.831
    RHS       target_1_12_2  2.831
    RHS       target_1_12_3  -0.16900000000000004
    RHS       target_once_1  1
    RHS       target_2_3_0  -0.16899999999999998
    RHS       target_2_3_1  3.831
    RHS       target_2_3_2  2.831
    RHS       target_2_3_3  -0.16900000000000004
    RHS       target_2_4_0  -0.16899999999999998
    RHS       target_2_4_1  3.831
    RHS       target_2_4_2  2.831
    RHS       target_2_4_3  -0.16900000000000004
    RHS       target_2_5_0  -0.16899999999999998
    RHS       target_2_5_1  3.831
    RHS       target_2_5_2  2.831
    RHS       target_2_5_3  -0.16900000000000004
    RHS       target_2_6_0  -0.16899999999999998
    RHS       target_2_6_1  3.831
    RHS       target_2_6_2  2.831
    RHS       target_2_6_3  -0.16900000000000004
    RHS       target_2_7_0  -0.16899999999999998
    RHS       target_2_7_1  3.831
    RHS       target_2_7_2  2.831
    RHS       target_2_7_3  -0.16900000000000004
    RHS       target_2_8_0  -0.16899999999999998
    RHS       target_2_8_1  3.831
    RHS       target_2_8_2  2.831
    RHS       target_2_8_3  -0.16900000000000004
    RHS       target_2_9_0  -0.16899999999999998
    RHS       target_2_9_1  3.831
    RHS       target_2_9_2  2.831
    RHS       target_2_9_3  -0.16900000000000004
    RHS       target_2_10_0  -0.16899999999999998
    RHS       target_2_10_1  3.831
    RHS       target_2_10_2  2.831
    RHS       target_2_10_3  -0.16900000000000004
    RHS       target_2_11_0  -0.16899999999999998
    RHS       target_2_11_1  3.831
    RHS       target_2_11_2  2.831
    RHS       target_2_11_3  -0.16900000000000004
    RHS       target_2_12_0  -0.16899999999999998
    RHS       target_2_12_1  3.831
    RHS       target_2_12_2  2.831
    RHS       target_2_12_3  -0.16900000000000004
    RHS       target_once_2  1
BOUNDS
 FX BND       rx_0_0    2.24
 FX BND       ry_0_0    2.14
 FX BND       xi_0_0    0
 FX BND       rx_0_1    2.24
 FX BND       ry_0_1    2.14
 FX BND       xi_0_1    0
 FX BND       rx_0_2    2.24
 FX BND       ry_0_2    2.14
 FX BND       xi_0_2    0
 FX BND       rx_0_3    2.24
 FX BND       ry_0_3    2.14
 FX BND       xi_0_3    0
 FX BND       rx_0_4    2.24
 FX BND       ry_0_4    2.14
 FX BND       xi_0_4    0
 FX BND       rx_0_5    2.24
 FX BND       ry_0_5    2.14
 FX BND       xi_0_5    0
 FX BND       rx_0_6    2.24
 FX BND       ry_0_6    2.14
 FX BND       xi_0_6    0
 FX BND       rx_0_7    2.24
 FX BND       ry_0_7    2.14
 FX BND       xi_0_7    0
 FX BND       rx_0_8    2.24
 FX BND       ry_0_8    2.14
 FX BND       xi_0_8    0
 FX BND       rx_0_9    2.24
 FX BND       ry_0_9    2.14
 FX BND       xi_0_9    0
 FX BND       rx_0_10   2.24
 FX BND       ry_0_10   2.14
 FX BND       xi_0_10   0
 FX BND       rx_0_11   2.24
 FX BND       ry_0_11   2.14
 FX BND       xi_0_11   0
 FX BND       rx_0_12   2.24
 FX BND       ry_0_12   2.14
 FX BND       xi_0_12   0
 FX BND       bori_0_0_0  0
 FX BND       bori_0_0_1  0
 FX BND       bori_0_0_2  0
 FX BND       bori_0_0_3  0
 FX BND       bori_0_0_4  0
 FX BND       bori_0_0_5  0
 FX BND       bori_0_0_6  0
 FX BND       bori_0_0_7  0
 FX BND       bori_0_0_8  1
 FX BND       bori_0_0_9  0
 FX BND       bori_0_0_10  0
 FX BND       bori_0_0_11  0
 BV BND       bori_0_1_0
 BV BND       bori_0_1_1
 BV BND       bori_0_1_2
 BV BND       bori_0_1_3
 BV BND       bori_0_1_4
 BV BND       bori_0_1_5
 BV BND       bori_0_1_6
 BV BND       bori_0_1_7
 BV BND       bori_0_1_8
 BV BND       bori_0_1_9
 BV BND       bori_0_1_10
 BV BND       bori_0_1_11
 BV BND       bori_0_2_0
 BV BND       bori_0_2_1
 BV BND       bori_0_2_2
 BV BND       bori_0_2_3
 BV BND       bori_0_2_4
 BV BND       bori_0_2_5
 BV BND       bori_0_2_6
 BV BND       bori_0_2_7
 BV BND       bori_0_2_8
 BV BND       bori_0_2_9
 BV BND       bori_0_2_10
 BV BND       bori_0_2_11
 BV BND       bori_0_3_0
 BV BND       bori_0_3_1
 BV BND       bori_0_3_2
 BV BND       bori_0_3_3
 BV BND       bori_0_3_4
 BV BND       bori_0_3_5
 BV BND       bori_0_3_6
 BV BND       bori_0_3_7
 BV BND       bori_0_3_8
 BV BND       bori_0_3_9
 BV BND       bori_0_3_10
 BV BND       bori_0_3_11
 BV BND       bori_0_4_0
 BV BND       bori_0_4_1
 BV BND       bori_0_4_2
 BV BND       bori_0_4_3
 BV BND       bori_0_4_4
 BV BND       bori_0_4_5
 BV BND       bori_0_4_6
 BV BND       bori_0_4_7
 BV BND       bori_0_4_8
 BV BND       bori_0_4_9
 BV BND       bori_0_4_10
 BV BND       bori_0_4_11
 BV BND       bori_0_5_0
 BV BND       bori_0_5_1
 BV BND       bori_0_5_2
 BV BND       bori_0_5_3
 BV BND       bori_0_5_4
 BV BND       bori_0_5_5
 BV BND       bori_0_5_6
 BV BND       bori_0_5_7
 BV BND       bori_0_5_8
 BV BND       bori_0_5_9
 BV BND       bori_0_5_10
 BV BND       bori_0_5_11
 BV BND       bori_0_6_0
 BV BND       bori_0_6_1
 BV BND       bori_0_6_2
 BV BND       bori_0_6_3
 BV BND       bori_0_6_4
 BV BND       bori_0_6_5
 BV BND       bori_0_6_6
 BV BND       bori_0_6_7
 BV BND       bori_0_6_8
 BV BND       bori_0_6_9
 BV BND       bori_0_6_10
 BV BND       bori_0_6_11
 BV BND       bori_0_7_0
 BV BND       bori_0_7_1
 BV BND       bori_0_7_2
 BV BND       bori_0_7_3
 BV BND       bori_0_7_4
 BV BND       bori_0_7_5
 BV BND       bori_0_7_6
 BV BND       bori_0_7_7
 BV BND       bori_0_7_8
 BV BND       bori_0_7_9
 BV BND       bori_0_7_10
 BV BND       bori_0_7_11
 BV BND       bori_0_8_0
 BV BND       bori_0_8_1
 BV BND       bori_0_8_2
 BV BND       bori_0_8_3
 BV BND       bori_0_8_4
 BV BND       bori_0_8_5
 BV BND       bori_0_8_6
 BV BND       bori_0_8_7
 BV BND       bori_0_8_8
 BV BND       bori_0_8_9
 BV BND       bori_0_8_10
 BV BND       bori_0_8_11
 BV BND       bori_0_9_0
 BV BND       bori_0_9_1
 BV BND       bori_0_9_2
 BV BND       bori_0_9_3
 BV BND       bori_0_9_4
 BV BND       bori_0_9_5
 BV BND       bori_0_9_6
 BV BND       bori_0_9_7
 BV BND       bori_0_9_8
 BV BND       bori_0_9_9
 BV BND       bori_0_9_10
 BV BND       bori_0_9_11
 BV BND       bori_0_10_0
 BV BND       bori_0_10_1
 BV BND       bori_0_10_2
 BV BND       bori_0_10_3
 BV BND       bori_0_10_4
 BV BND       bori_0_10_5
 BV BND       bori_0_10_6
 BV BND       bori_0_10_7
 BV BND       bori_0_10_8
 BV BND       bori_0_10_9
 BV BND       bori_0_10_10
 BV BND       bori_0_10_11
 BV BND       bori_0_11_0
 BV BND       bori_0_11_1
 BV BND       bori_0_11_2
 BV BND       bori_0_11_3
 BV BND       bori_0_11_4
 BV BND       bori_0_11_5
 BV BND       bori_0_11_6
 BV BND       bori_0_11_7
 BV BND       bori_0_11_8
 BV BND       bori_0_11_9
 BV BND       bori_0_11_10
 BV BND       bori_0_11_11
 BV BND       bori_0_12_0
 BV BND       bori_0_12_1
 BV BND       bori_0_12_2
 BV BND       bori_0_12_3
 BV BND       bori_0_12_4
 BV BND       bori_0_12_5
 BV BND       bori_0_12_6
 BV BND       bori_0_12_7
 BV BND       bori_0_12_8
 BV BND       bori_0_12_9
 BV BND       bori_0_12_10
 BV BND       bori_0_12_11
 FX BND       a_0_0     0
 FX BND       sigma_0_0  0
 FX BND       dx_0_0    -0
 FX BND       dy_0_0    -0
 FX BND       a_0_1     0
 FX BND       sigma_0_1  0
 FX BND       dx_0_1    -0
 FX BND       dy_0_1    -0
 FX BND       a_0_2     0
 FX BND       sigma_0_2  0
 FX BND       dx_0_2    -0
 FX BND       dy_0_2    -0
 FX BND       a_0_3     0
 FX BND       sigma_0_3  0
 FX BND       dx_0_3    -0
 FX BND       dy_0_3    -0
 FX BND       a_0_4     0
 FX BND       sigma_0_4  0
 FX BND       dx_0_4    -0
 FX BND       dy_0_4    -0
 FX BND       a_0_5     0
 FX BND       sigma_0_5  0
 FX BND       dx_0_5    -0
 FX BND       dy_0_5    -0
 FX BND       a_0_6     0
 FX BND       sigma_0_6  0
 FX BND       dx_0_6    -0
 FX BND       dy_0_6    -0
 FX BND       a_0_7     0
 FX BND       sigma_0_7  0
 FX BND       dx_0_7    -0
 FX BND       dy_0_7    -0
 FX BND       a_0_8     0
 FX BND       sigma_0_8  0
 FX BND       dx_0_8    -0
 FX BND       dy_0_8    -0
 FX BND       a_0_9     0
 FX BND       sigma_0_9  0
 FX BND       dx_0_9    -0
 FX BND       dy_0_9    -0
 FX BND       a_0_10    0
 FX BND       sigma_0_10  0
 FX BND       dx_0_10   -0
 FX BND       dy_0_10   -0
 FX BND       a_0_11    0
 FX BND       sigma_0_11  0
 FX BND       dx_0_11   -0
 FX BND       dy_0_11   -0
 FX BND       rx_1_0    1.84
 FX BND       ry_1_0    1.49
 FX BND       xi_1_0    0
 LO BND       rx_1_1    0.16899999999999998
 UP BND       rx_1_1    3.831
 LO BND       ry_1_1    0.16899999999999998
 UP BND       ry_1_1    2.831
 UP BND       xi_1_1    0.22
 LO BND       rx_1_2    0.16899999999999998
 UP BND       rx_1_2    3.831
 LO BND       ry_1_2    0.16899999999999998
 UP BND       ry_1_2    2.831
 UP BND       xi_1_2    0.22
 LO BND       rx_1_3    0.16899999999999998
 UP BND       rx_1_3    3.831
 LO BND       ry_1_3    0.16899999999999998
 UP BND       ry_1_3    2.831
 UP BND       xi_1_3    0.22
 LO BND       rx_1_4    0.16899999999999998
 UP BND       rx_1_4    3.831
 LO BND       ry_1_4    0.16899999999999998
 UP BND       ry_1_4    2.831
 UP BND       xi_1_4    0.22
 LO BND       rx_1_5    0.16899999999999998
 UP BND       rx_1_5    3.831
 LO BND       ry_1_5    0.16899999999999998
 UP BND       ry_1_5    2.831
 UP BND       xi_1_5    0.22
 LO BND       rx_1_6    0.16899999999999998
 UP BND       rx_1_6    3.831
 LO BND       ry_1_6    0.16899999999999998
 UP BND       ry_1_6    2.831
 UP BND       xi_1_6    0.22
 LO BND       rx_1_7    0.16899999999999998
 UP BND       rx_1_7    3.831
 LO BND       ry_1_7    0.16899999999999998
 UP BND       ry_1_7    2.831
 UP BND       xi_1_7    0.22
 LO BND       rx_1_8    0.16899999999999998
 UP BND       rx_1_8    3.831
 LO BND       ry_1_8    0.16899999999999998
 UP BND       ry_1_8    2.831
 UP BND       xi_1_8    0.22
 LO BND       rx_1_9    0.16899999999999998
 UP BND       rx_1_9    3.831
 LO BND       ry_1_9    0.16899999999999998
 UP BND       ry_1_9    2.831
 UP BND       xi_1_9    0.22
 LO BND       rx_1_10   0.16899999999999998
 UP BND       rx_1_10   3.831
 LO BND       ry_1_10   0.16899999999999998
 UP BND       ry_1_10   2.831
 UP BND       xi_1_10   0.22
 LO BND       rx_1_11   0.16899999999999998
 UP BND       rx_1_11   3.831
 LO BND       ry_1_11   0.16899999999999998
 UP BND       ry_1_11   2.831
 UP BND       xi_1_11   0.22
 LO BND       rx_1_12   0.16899999999999998
 UP BND       rx_1_12   3.831
 LO BND       ry_1_12   0.16899999999999998
 UP BND       ry_1_12   2.831
 UP BND       xi_1_12   0.22
 FX BND       bori_1_0_0  0
 FX BND       bori_1_0_1  0
 FX BND       bori_1_0_2  0
 FX BND       bori_1_0_3  0
 FX BND       bori_1_0_4  0
 FX BND       bori_1_0_5  0
 FX BND       bori_1_0_6  0
 FX BND       bori_1_0_7  1
 FX BND       bori_1_0_8  0
 FX BND       bori_1_0_9  0
 FX BND       bori_1_0_10  0
 FX BND       bori_1_0_11  0
 BV BND       bori_1_1_0
 BV BND       bori_1_1_1
 BV BND       bori_1_1_2
 BV BND       bori_1_1_3
 BV BND       bori_1_1_4
 BV BND       bori_1_1_5
 BV BND       bori_1_1_6
 BV BND       bori_1_1_7
 BV BND       bori_1_1_8
 BV BND       bori_1_1_9
 BV BND       bori_1_1_10
 BV BND       bori_1_1_11
 BV BND       bori_1_2_0
 BV BND       bori_1_2_1
 BV BND       bori_1_2_2
 BV BND       bori_1_2_3
 BV BND       bori_1_2_4
 BV BND       bori_1_2_5
 BV BND       bori_1_2_6
 BV BND       bori_1_2_7
 BV BND       bori_1_2_8
 BV BND       bori_1_2_9
 BV BND       bori_1_2_10
 BV BND       bori_1_2_11
 BV BND       bori_1_3_0
 BV BND       bori_1_3_1
 BV BND       bori_1_3_2
 BV BND       bori_1_3_3
 BV BND       bori_1_3_4
 BV BND       bori_1_3_5
 BV BND       bori_1_3_6
 BV BND       bori_1_3_7
 BV BND       bori_1_3_8
 BV BND       bori_1_3_9
 BV BND       bori_1_3_10
 BV BND       bori_1_3_11
 BV BND       bori_1_4_0
 BV BND       bori_1_4_1
 BV BND       bori_1_4_2
 BV BND       bori_1_4_3
 BV BND       bori_1_4_4
 BV BND       bori_1_4_5
 BV BND       bori_1_4_6
 BV BND       bori_1_4_7
 BV BND       bori_1_4_8
 BV BND       bori_1_4_9
 BV BND       bori_1_4_10
 BV BND       bori_1_4_11
 BV BND       bori_1_5_0
 BV BND       bori_1_5_1
 BV BND       bori_1_5_2
 BV BND       bori_1_5_3
 BV BND       bori_1_5_4
 BV BND       bori_1_5_5
 BV BND       bori_1_5_6
 BV BND       bori_1_5_7
 BV BND       bori_1_5_8
 BV BND       bori_1_5_9
 BV BND       bori_1_5_10
 BV BND       bori_1_5_11
 BV BND       bori_1_6_0
 BV BND       bori_1_6_1
 BV BND       bori_1_6_2
 BV BND       bori_1_6_3
 BV BND       bori_1_6_4
 BV BND       bori_1_6_5
 BV BND       bori_1_6_6
 BV BND       bori_1_6_7
 BV BND       bori_1_6_8
 BV BND       bori_1_6_9
 BV BND       bori_1_6_10
 BV BND       bori_1_6_11
 BV BND       bori_1_7_0
 BV BND       bori_1_7_1
 BV BND       bori_1_7_2
 BV BND       bori_1_7_3
 BV BND       bori_1_7_4
 BV BND       bori_1_7_5
 BV BND       bori_1_7_6
 BV BND       bori_1_7_7
 BV BND       bori_1_7_8
 BV BND       bori_1_7_9
 BV BND       bori_1_7_10
 BV BND       bori_1_7_11
 BV BND       bori_1_8_0
 BV BND       bori_1_8_1
 BV BND       bori_1_8_2
 BV BND       bori_1_8_3
 BV BND       bori_1_8_4
 BV BND       bori_1_8_5
 BV BND       bori_1_8_6
 BV BND       bori_1_8_7
 BV BND       bori_1_8_8
 BV BND       bori_1_8_9
 BV BND       bori_1_8_10
 BV BND       bori_1_8_11
 BV BND       bori_1_9_0
 BV BND       bori_1_9_1
 BV BND       bori_1_9_2
 BV BND       bori_1_9_3
 BV BND       bori_1_9_4
 BV BND       bori_1_9_5
 BV BND       bori_1_9_6
 BV BND       bori_1_9_7
 BV BND       bori_1_9_8
 BV BND       bori_1_9_9
 BV BND       bori_1_9_10
 BV BND       bori_1_9_11
 BV BND       bori_1_10_0
 BV BND       bori_1_10_1
 BV BND       bori_1_10_2
 BV BND       bori_1_10_3
 BV BND       bori_1_10_4
 BV BND       bori_1_10_5
 BV BND       bori_1_10_6
 BV BND       bori_1_10_7
 BV BND       bori_1_10_8
 BV BND       bori_1_10_9
 BV BND       bori_1_10_10
 BV BND       bori_1_10_11
 BV BND       bori_1_11_0
 BV BND       bori_1_11_1
 BV BND       bori_1_11_2
 BV BND       bori_1_11_3
 BV BND       bori_1_11_4
 BV BND       bori_1_11_5
 BV BND       bori_1_11_6
 BV BND       bori_1_11_7
 BV BND       bori_1_11_8
 BV BND       bori_1_11_9
 BV BND       bori_1_11_10
 BV BND       bori_1_11_11
 BV BND       bori_1_12_0
 BV BND       bori_1_12_1
 BV BND       bori_1_12_2
 BV BND       bori_1_12_3
 BV BND       bori_1_12_4
 BV BND       bori_1_12_5
 BV BND       bori_1_12_6
 BV BND       bori_1_12_7
 BV BND       bori_1_12_8
 BV BND       bori_1_12_9
 BV BND       bori_1_12_10
 BV BND       bori_1_12_11
 LO BND       a_1_0     -0.1
 UP BND       a_1_0     0.1
 UP BND       sigma_1_0  0.88
 LO BND       dx_1_0    -0.88
 UP BND       dx_1_0    0.88
 LO BND       dy_1_0    -0.88
 UP BND       dy_1_0    0.88
 UP BND       sigma_1_0_7  0.88
 LO BND       a_1_1     -0.1
 UP BND       a_1_1     0.1
 UP BND       sigma_1_1  0.88
 LO BND       dx_1_1    -0.88
 UP BND       dx_1_1    0.88
 LO BND       dy_1_1    -0.88
 UP BND       dy_1_1    0.88
 UP BND       sigma_1_1_0  0.88
 UP BND       sigma_1_1_1  0.88
 UP BND       sigma_1_1_2  0.88
 UP BND       sigma_1_1_3  0.88
 UP BND       sigma_1_1_4  0.88
 UP BND       sigma_1_1_5  0.88
 UP BND       sigma_1_1_6  0.88
 UP BND       sigma_1_1_7  0.88
 UP BND       sigma_1_1_8  0.88
 UP BND       sigma_1_1_9  0.88
 UP BND       sigma_1_1_10  0.88
 UP BND       sigma_1_1_11  0.88
 LO BND       a_1_2     -0.1
 UP BND       a_1_2     0.1
 UP BND       sigma_1_2  0.88
 LO BND       dx_1_2    -0.88
 UP BND       dx_1_2    0.88
 LO BND       dy_1_2    -0.88
 UP BND       dy_1_2    0.88
 UP BND       sigma_1_2_0  0.88
 UP BND       sigma_1_2_1  0.88
 UP BND       sigma_1_2_2  0.88
 UP BND       sigma_1_2_3  0.88
 UP BND       sigma_1_2_4  0.88
 UP BND       sigma_1_2_5  0.88
 UP BND       sigma_1_2_6  0.88
 UP BND       sigma_1_2_7  0.88
 UP BND       sigma_1_2_8  0.88
 UP BND       sigma_1_2_9  0.88
 UP BND       sigma_1_2_10  0.88
 UP BND       sigma_1_2_11  0.88
 LO BND       a_1_3     -0.1
 UP BND       a_1_3     0.1
 UP BND       sigma_1_3  0.88
 LO BND       dx_1_3    -0.88
 UP BND       dx_1_3    0.88
 LO BND       dy_1_3    -0.88
 UP BND       dy_1_3    0.88
 UP BND       sigma_1_3_0  0.88
 UP BND       sigma_1_3_1  0.88
 UP BND       sigma_1_3_2  0.88
 UP BND       sigma_1_3_3  0.88
 UP BND       sigma_1_3_4  0.88
 UP BND       sigma_1_3_5  0.88
 UP BND       sigma_1_3_6  0.88
 UP BND       sigma_1_3_7  0.88
 UP BND       sigma_1_3_8  0.88
 UP BND       sigma_1_3_9  0.88
 UP BND       sigma_1_3_10  0.88
 UP BND       sigma_1_3_11  0.88
 LO BND       a_1_4     -0.1
 UP BND       a_1_4     0.1
 UP BND       sigma_1_4  0.88
 LO BND       dx_1_4    -0.88
 UP BND       dx_1_4    0.88
 LO BND       dy_1_4    -0.88
 UP BND       dy_1_4    0.88
 UP BND       sigma_1_4_0  0.88
 UP BND       sigma_1_4_1  0.88
 UP BND       sigma_1_4_2  0.88
 UP BND       sigma_1_4_3  0.88
 UP BND       sigma_1_4_4  0.88
 UP BND       sigma_1_4_5  0.88
 UP BND       sigma_1_4_6  0.88
 UP BND       sigma_1_4_7  0.88
 UP BND       sigma_1_4_8  0.88
 UP BND       sigma_1_4_9  0.88
 UP BND       sigma_1_4_10  0.88
 UP BND       sigma_1_4_11  0.88
 LO BND       a_1_5     -0.1
 UP BND       a_1_5     0.1
 UP BND       sigma_1_5  0.88
 LO BND       dx_1_5    -0.88
 UP BND       dx_1_5    0.88
 LO BND       dy_1_5    -0.88
 UP BND       dy_1_5    0.88
 UP BND       sigma_1_5_0  0.88
 UP BND       sigma_1_5_1  0.88
 UP BND       sigma_1_5_2  0.88
 UP BND       sigma_1_5_3  0.88
 UP BND       sigma_1_5_4  0.88
 UP BND       sigma_1_5_5  0.88
 UP BND       sigma_1_5_6  0.88
 UP BND       sigma_1_5_7  0.88
 UP BND       sigma_1_5_8  0.88
 UP BND       sigma_1_5_9  0.88
 UP BND       sigma_1_5_10  0.88
 UP BND       sigma_1_5_11  0.88
 LO BND       a_1_6     -0.1
 UP BND       a_1_6     0.1
 UP BND       sigma_1_6  0.88
 LO BND       dx_1_6    -0.88
 UP BND       dx_1_6    0.88
 LO BND       dy_1_6    -0.88
 UP BND       dy_1_6    0.88
 UP BND       sigma_1_6_0  0.88
 UP BND       sigma_1_6_1  0.88
 UP BND       sigma_1_6_2  0.88
 UP BND       sigma_1_6_3  0.88
 UP BND       sigma_1_6_4  0.88
 UP BND       sigma_1_6_5  0.88
 UP BND       sigma_1_6_6  0.88
 UP BND       sigma_1_6_7  0.88
 UP BND       sigma_1_6_8  0.88
 UP BND       sigma_1_6_9  0.88
 UP BND       sigma_1_6_10  0.88
 UP BND       sigma_1_6_11  0.88
 LO BND       a_1_7     -0.1
 UP BND       a_1_7     0.1
 UP BND       sigma_1_7  0.88
 LO BND       dx_1_7    -0.88
 UP BND       dx_1_7    0.88
 LO BND       dy_1_7    -0.88
 UP BND       dy_1_7    0.88
 UP BND       sigma_1_7_0  0.88
 UP BND       sigma_1_7_1  0.88
 UP BND       sigma_1_7_2  0.88
 UP BND       sigma_1_7_3  0.88
 UP BND       sigma_1_7_4  0.88
 UP BND       sigma_1_7_5  0.88
 UP BND       sigma_1_7_6  0.88
 UP BND       sigma_1_7_7  0.88
 UP BND       sigma_1_7_8  0.88
 UP BND       sigma_1_7_9  0.88
 UP BND       sigma_1_7_10  0.88
 UP BND       sigma_1_7_11  0.88
 LO BND       a_1_8     -0.1
 UP BND       a_1_8     0.1
 UP BND       sigma_1_8  0.88
 LO BND       dx_1_8    -0.88
 UP BND       dx_1_8    0.88
 LO BND       dy_1_8    -0.88
 UP BND       dy_1_8    0.88
 UP BND       sigma_1_8_0  0.88
 UP BND       sigma_1_8_1  0.88
 UP BND       sigma_1_8_2  0.88
 UP BND       sigma_1_8_3  0.88
 UP BND       sigma_1_8_4  0.88
 UP BND       sigma_1_8_5  0.88
 UP BND       sigma_1_8_6  0.88
 UP BND       sigma_1_8_7  0.88
 UP BND       sigma_1_8_8  0.88
 UP BND       sigma_1_8_9  0.88
 UP BND       sigma_1_8_10  0.88
 UP BND       sigma_1_8_11  0.88
 LO BND       a_1_9     -0.1
 UP BND       a_1_9     0.1
 UP BND       sigma_1_9  0.88
 LO BND       dx_1_9    -0.88
 UP BND       dx_1_9    0.88
 LO BND       dy_1_9    -0.88
 UP BND       dy_1_9    0.88
 UP BND       sigma_1_9_0  0.88
 UP BND       sigma_1_9_1  0.88
 UP BND       sigma_1_9_2  0.88
 UP BND       sigma_1_9_3  0.88
 UP BND       sigma_1_9_4  0.88
 UP BND       sigma_1_9_5  0.88
 UP BND       sigma_1_9_6  0.88
 UP BND       sigma_1_9_7  0.88
 UP BND       sigma_1_9_8  0.88
 UP BND       sigma_1_9_9  0.88
 UP BND       sigma_1_9_10  0.88
 UP BND       sigma_1_9_11  0.88
 LO BND       a_1_10    -0.1
 UP BND       a_1_10    0.1
 UP BND       sigma_1_10  0.88
 LO BND       dx_1_10   -0.88
 UP BND       dx_1_10   0.88
 LO BND       dy_1_10   -0.88
 UP BND       dy_1_10   0.88
 UP BND       sigma_1_10_0  0.88
 UP BND       sigma_1_10_1  0.88
 UP BND       sigma_1_10_2  0.88
 UP BND       sigma_1_10_3  0.88
 UP BND       sigma_1_10_4  0.88
 UP BND       sigma_1_10_5  0.88
 UP BND       sigma_1_10_6  0.88
 UP BND       sigma_1_10_7  0.88
 UP BND       sigma_1_10_8  0.88
 UP BND       sigma_1_10_9  0.88
 UP BND       sigma_1_10_10  0.88
 UP BND       sigma_1_10_11  0.88
 LO BND       a_1_11    -0.1
 UP BND       a_1_11    0.1
 UP BND       sigma_1_11  0.88
 LO BND       dx_1_11   -0.88
 UP BND       dx_1_11   0.88
 LO BND       dy_1_11   -0.88
 UP BND       dy_1_11   0.88
 UP BND       sigma_1_11_0  0.88
 UP BND       sigma_1_11_1  0.88
 UP BND       sigma_1_11_2  0.88
 UP BND       sigma_1_11_3  0.88
 UP BND       sigma_1_11_4  0.88
 UP BND       sigma_1_11_5  0.88
 UP BND       sigma_1_11_6  0.88
 UP BND       sigma_1_11_7  0.88
 UP BND       sigma_1_11_8  0.88
 UP BND       sigma_1_11_9  0.88
 UP BND       sigma_1_11_10  0.88
 UP BND       sigma_1_11_11  0.88
 FX BND       lead_x_0_0  0
 FX BND       lead_y_0_0  0
 FX BND       lead_x_0_1  0
 FX BND       lead_y_0_1  0
 FX BND       lead_x_0_2  0
 FX BND       lead_y_0_2  0
 FX BND       lead_x_0_3  0
 FX BND       lead_y_0_3  0
 FX BND       lead_x_0_4  0
 FX BND       lead_y_0_4  0
 FX BND       lead_x_0_5  0
 FX BND       lead_y_0_5  0
 FX BND       lead_x_0_6  0
 FX BND       lead_y_0_6  0
 FX BND       lead_x_0_7  0
 FX BND       lead_y_0_7  0
 FX BND       lead_x_0_8  0
 FX BND       lead_y_0_8  0
 FX BND       lead_x_0_9  0
 FX BND       lead_y_0_9  0
 FX BND       lead_x_0_10  0
 FX BND       lead_y_0_10  0
 FX BND       lead_x_0_11  0
 FX BND       lead_y_0_11  0
 FX BND       lead_x_1_0  0
 FX BND       lead_y_1_0  0
 LO BND       lead_x_1_1  -0.44
 UP BND       lead_x_1_1  0.44
 LO BND       lead_y_1_1  -0.44
 UP BND       lead_y_1_1  0.44
 LO BND       lead_x_1_2  -0.44
 UP BND       lead_x_1_2  0.44
 LO BND       lead_y_1_2  -0.44
 UP BND       lead_y_1_2  0.44
 LO BND       lead_x_1_3  -0.44
 UP BND       lead_x_1_3  0.44
 LO BND       lead_y_1_3  -0.44
 UP BND       lead_y_1_3  0.44
 LO BND       lead_x_1_4  -0.44
 UP BND       lead_x_1_4  0.44
 LO BND       lead_y_1_4  -0.44
 UP BND       lead_y_1_4  0.44
 LO BND       lead_x_1_5  -0.44
 UP BND       lead_x_1_5  0.44
 LO BND       lead_y_1_5  -0.44
 UP BND       lead_y_1_5  0.44
 LO BND       lead_x_1_6  -0.44
 UP BND       lead_x_1_6  0.44
 LO BND       lead_y_1_6  -0.44
 UP BND       lead_y_1_6  0.44
 LO BND       lead_x_1_7  -0.44
 UP BND       lead_x_1_7  0.44
 LO BND       lead_y_1_7  -0.44
 UP BND       lead_y_1_7  0.44
 LO BND       lead_x_1_8  -0.44
 UP BND       lead_x_1_8  0.44
 LO BND       lead_y_1_8  -0.44
 UP BND       lead_y_1_8  0.44
 LO BND       lead_x_1_9  -0.44
 UP BND       lead_x_1_9  0.44
 LO BND       lead_y_1_9  -0.44
 UP BND       lead_y_1_9  0.44
 LO BND       lead_x_1_10  -0.44
 UP BND       lead_x_1_10  0.44
 LO BND       lead_y_1_10  -0.44
 UP BND       lead_y_1_10  0.44
 LO BND       lead_x_1_11  -0.44
 UP BND       lead_x_1_11  0.44
 LO BND       lead_y_1_11  -0.44
 UP BND       lead_y_1_11  0.44
 UP BND       zhead_0_0_8_6  1
 UP BND       zhead_0_0_8_7  1
 UP BND       zhead_0_0_8_8  1
 UP BND       zhead_0_0_8_9  1
 UP BND       zhead_0_0_8_10  1
 UP BND       dpsiabs_0_0  1.0471975511965976
 UP BND       zhead_0_1_0_0  1
 UP BND       zhead_0_1_0_1  1
 UP BND       zhead_0_1_0_2  1
 UP BND       zhead_0_1_0_10  1
 UP BND       zhead_0_1_0_11  1
 UP BND       zhead_0_1_1_0  1
 UP BND       zhead_0_1_1_1  1
 UP BND       zhead_0_1_1_2  1
 UP BND       zhead_0_1_1_3  1
 UP BND       zhead_0_1_1_11  1
 UP BND       zhead_0_1_2_0  1
 UP BND       zhead_0_1_2_1  1
 UP BND       zhead_0_1_2_2  1
 UP BND       zhead_0_1_2_3  1
 UP BND       zhead_0_1_2_4  1
 UP BND       zhead_0_1_3_1  1
 UP BND       zhead_0_1_3_2  1
 UP BND       zhead_0_1_3_3  1
 UP BND       zhead_0_1_3_4  1
 UP BND       zhead_0_1_3_5  1
 UP BND       zhead_0_1_4_2  1
 UP BND       zhead_0_1_4_3  1
 UP BND       zhead_0_1_4_4  1
 UP BND       zhead_0_1_4_5  1
 UP BND       zhead_0_1_4_6  1
 UP BND       zhead_0_1_5_3  1
 UP BND       zhead_0_1_5_4  1
 UP BND       zhead_0_1_5_5  1
 UP BND       zhead_0_1_5_6  1
 UP BND       zhead_0_1_5_7  1
 UP BND       zhead_0_1_6_4  1
 UP BND       zhead_0_1_6_5  1
 UP BND       zhead_0_1_6_6  1
 UP BND       zhead_0_1_6_7  1
 UP BND       zhead_0_1_6_8  1
 UP BND       zhead_0_1_7_5  1
 UP BND       zhead_0_1_7_6  1
 UP BND       zhead_0_1_7_7  1
 UP BND       zhead_0_1_7_8  1
 UP BND       zhead_0_1_7_9  1
 UP BND       zhead_0_1_8_6  1
 UP BND       zhead_0_1_8_7  1
 UP BND       zhead_0_1_8_8  1
 UP BND       zhead_0_1_8_9  1
 UP BND       zhead_0_1_8_10  1
 UP BND       zhead_0_1_9_7  1
 UP BND       zhead_0_1_9_8  1
 UP BND       zhead_0_1_9_9  1
 UP BND       zhead_0_1_9_10  1
 UP BND       zhead_0_1_9_11  1
 UP BND       zhead_0_1_10_0  1
 UP BND       zhead_0_1_10_8  1
 UP BND       zhead_0_1_10_9  1
 UP BND       zhead_0_1_10_10  1
 UP BND       zhead_0_1_10_11  1
 UP BND       zhead_0_1_11_0  1
 UP BND       zhead_0_1_11_1  1
 UP BND       zhead_0_1_11_9  1
 UP BND       zhead_0_1_11_10  1
 UP BND       zhead_0_1_11_11  1
 UP BND       dpsiabs_0_1  1.0471975511965976
 UP BND       zhead_0_2_0_0  1
 UP BND       zhead_0_2_0_1  1
 UP BND       zhead_0_2_0_2  1
 UP BND       zhead_0_2_0_10  1
 UP BND       zhead_0_2_0_11  1
 UP BND       zhead_0_2_1_0  1
 UP BND       zhead_0_2_1_1  1
 UP BND       zhead_0_2_1_2  1
 UP BND       zhead_0_2_1_3  1
 UP BND       zhead_0_2_1_11  1
 UP BND       zhead_0_2_2_0  1
 UP BND       zhead_0_2_2_1  1
 UP BND       zhead_0_2_2_2  1
 UP BND       zhead_0_2_2_3  1
 UP BND       zhead_0_2_2_4  1
 UP BND       zhead_0_2_3_1  1
 UP BND       zhead_0_2_3_2  1
 UP BND       zhead_0_2_3_3  1
 UP BND       zhead_0_2_3_4  1
 UP BND       zhead_0_2_3_5  1
 UP BND       zhead_0_2_4_2  1
 UP BND       zhead_0_2_4_3  1
 UP BND       zhead_0_2_4_4  1
 UP BND       zhead_0_2_4_5  1
 UP BND       zhead_0_2_4_6  1
 UP BND       zhead_0_2_5_3  1
 UP BND       zhead_0_2_5_4  1
 UP BND       zhead_0_2_5_5  1
 UP BND       zhead_0_2_5_6  1
 UP BND       zhead_0_2_5_7  1
 UP BND       zhead_0_2_6_4  1
 UP BND       zhead_0_2_6_5  1
 UP BND       zhead_0_2_6_6  1
 UP BND       zhead_0_2_6_7  1
 UP BND       zhead_0_2_6_8  1
 UP BND       zhead_0_2_7_5  1
 UP BND       zhead_0_2_7_6  1
 UP BND       zhead_0_2_7_7  1
 UP BND       zhead_0_2_7_8  1
 UP BND       zhead_0_2_7_9  1
 UP BND       zhead_0_2_8_6  1
 UP BND       zhead_0_2_8_7  1
 UP BND       zhead_0_2_8_8  1
 UP BND       zhead_0_2_8_9  1
 UP BND       zhead_0_2_8_10  1
 UP BND       zhead_0_2_9_7  1
 UP BND       zhead_0_2_9_8  1
 UP BND       zhead_0_2_9_9  1
 UP BND       zhead_0_2_9_10  1
 UP BND       zhead_0_2_9_11  1
 UP BND       zhead_0_2_10_0  1
 UP BND       zhead_0_2_10_8  1
 UP BND       zhead_0_2_10_9  1
 UP BND       zhead_0_2_10_10  1
 UP BND       zhead_0_2_10_11  1
 UP BND       zhead_0_2_11_0  1
 UP BND       zhead_0_2_11_1  1
 UP BND       zhead_0_2_11_9  1
 UP BND       zhead_0_2_11_10  1
 UP BND       zhead_0_2_11_11  1
 UP BND       dpsiabs_0_2  1.0471975511965976
 UP BND       zhead_0_3_0_0  1
 UP BND       zhead_0_3_0_1  1
 UP BND       zhead_0_3_0_2  1
 UP BND       zhead_0_3_0_10  1
 UP BND       zhead_0_3_0_11  1
 UP BND       zhead_0_3_1_0  1
 UP BND       zhead_0_3_1_1  1
 UP BND       zhead_0_3_1_2  1
 UP BND       zhead_0_3_1_3  1
 UP BND       zhead_0_3_1_11  1
 UP BND       zhead_0_3_2_0  1
 UP BND       zhead_0_3_2_1  1
 UP BND       zhead_0_3_2_2  1
 UP BND       zhead_0_3_2_3  1
 UP BND       zhead_0_3_2_4  1
 UP BND       zhead_0_3_3_1  1
 UP BND       zhead_0_3_3_2  1
 UP BND       zhead_0_3_3_3  1
 UP BND       zhead_0_3_3_4  1
 UP BND       zhead_0_3_3_5  1
 UP BND       zhead_0_3_4_2  1
 UP BND       zhead_0_3_4_3  1
 UP BND       zhead_0_3_4_4  1
 UP BND       zhead_0_3_4_5  1
 UP BND       zhead_0_3_4_6  1
 UP BND       zhead_0_3_5_3  1
 UP BND       zhead_0_3_5_4  1
 UP BND       zhead_0_3_5_5  1
 UP BND       zhead_0_3_5_6  1
 UP BND       zhead_0_3_5_7  1
 UP BND       zhead_0_3_6_4  1
 UP BND       zhead_0_3_6_5  1
 UP BND       zhead_0_3_6_6  1
 UP BND       zhead_0_3_6_7  1
 UP BND       zhead_0_3_6_8  1
 UP BND       zhead_0_3_7_5  1
 UP BND       zhead_0_3_7_6  1
 UP BND       zhead_0_3_7_7  1
 UP BND       zhead_0_3_7_8  1
 UP BND       zhead_0_3_7_9  1
 UP BND       zhead_0_3_8_6  1
 UP BND       zhead_0_3_8_7  1
 UP BND       zhead_0_3_8_8  1
 UP BND       zhead_0_3_8_9  1
 UP BND       zhead_0_3_8_10  1
 UP BND       zhead_0_3_9_7  1
 UP BND       zhead_0_3_9_8  1
 UP BND       zhead_0_3_9_9  1
 UP BND       zhead_0_3_9_10  1
 UP BND       zhead_0_3_9_11  1
 UP BND       zhead_0_3_10_0  1
 UP BND       zhead_0_3_10_8  1
 UP BND       zhead_0_3_10_9  1
 UP BND       zhead_0_3_10_10  1
 UP BND       zhead_0_3_10_11  1
 UP BND       zhead_0_3_11_0  1
 UP BND       zhead_0_3_11_1  1
 UP BND       zhead_0_3_11_9  1
 UP BND       zhead_0_3_11_10  1
 UP BND       zhead_0_3_11_11  1
 UP BND       dpsiabs_0_3  1.0471975511965976
 UP BND       zhead_0_4_0_0  1
 UP BND       zhead_0_4_0_1  1
 UP BND       zhead_0_4_0_2  1
 UP BND       zhead_0_4_0_10  1
 UP BND       zhead_0_4_0_11  1
 UP BND       zhead_0_4_1_0  1
 UP BND       zhead_0_4_1_1  1
 UP BND       zhead_0_4_1_2  1
 UP BND       zhead_0_4_1_3  1
 UP BND       zhead_0_4_1_11  1
 UP BND       zhead_0_4_2_0  1
 UP BND       zhead_0_4_2_1  1
 UP BND       zhead_0_4_2_2  1
 UP BND       zhead_0_4_2_3  1
 UP BND       zhead_0_4_2_4  1
 UP BND       zhead_0_4_3_1  1
 UP BND       zhead_0_4_3_2  1
 UP BND       zhead_0_4_3_3  1
 UP BND       zhead_0_4_3_4  1
 UP BND       zhead_0_4_3_5  1
 UP BND       zhead_0_4_4_2  1
 UP BND       zhead_0_4_4_3  1
 UP BND       zhead_0_4_4_4  1
 UP BND       zhead_0_4_4_5  1
 UP BND       zhead_0_4_4_6  1
 UP BND       zhead_0_4_5_3  1
 UP BND       zhead_0_4_5_4  1
 UP BND       zhead_0_4_5_5  1
 UP BND       zhead_0_4_5_6  1
 UP BND       zhead_0_4_5_7  1
 UP BND       zhead_0_4_6_4  1
 UP BND       zhead_0_4_6_5  1
 UP BND       zhead_0_4_6_6  1
 UP BND       zhead_0_4_6_7  1
 UP BND       zhead_0_4_6_8  1
 UP BND       zhead_0_4_7_5  1
 UP BND       zhead_0_4_7_6  1
 UP BND       zhead_0_4_7_7  1
 UP BND       zhead_0_4_7_8  1
 UP BND       zhead_0_4_7_9  1
 UP BND       zhead_0_4_8_6  1
 UP BND       zhead_0_4_8_7  1
 UP BND       zhead_0_4_8_8  1
 UP BND       zhead_0_4_8_9  1
 UP BND       zhead_0_4_8_10  1
 UP BND       zhead_0_4_9_7  1
 UP BND       zhead_0_4_9_8  1
 UP BND       zhead_0_4_9_9  1
 UP BND       zhead_0_4_9_10  1
 UP BND       zhead_0_4_9_11  1
 UP BND       zhead_0_4_10_0  1
 UP BND       zhead_0_4_10_8  1
 UP BND       zhead_0_4_10_9  1
 UP BND       zhead_0_4_10_10  1
 UP BND       zhead_0_4_10_11  1
 UP BND       zhead_0_4_11_0  1
 UP BND       zhead_0_4_11_1  1
 UP BND       zhead_0_4_11_9  1
 UP BND       zhead_0_4_11_10  1
 UP BND       zhead_0_4_11_11  1
 UP BND       dpsiabs_0_4  1.0471975511965976
 UP BND       zhead_0_5_0_0  1
 UP BND       zhead_0_5_0_1  1
 UP BND       zhead_0_5_0_2  1
 UP BND       zhead_0_5_0_10  1
 UP BND       zhead_0_5_0_11  1
 UP BND       zhead_0_5_1_0  1
 UP BND       zhead_0_5_1_1  1
 UP BND       zhead_0_5_1_2  1
 UP BND       zhead_0_5_1_3  1
 UP BND       zhead_0_5_1_11  1
 UP BND       zhead_0_5_2_0  1
 UP BND       zhead_0_5_2_1  1
 UP BND       zhead_0_5_2_2  1
 UP BND       zhead_0_5_2_3  1
 UP BND       zhead_0_5_2_4  1
 UP BND       zhead_0_5_3_1  1
 UP BND       zhead_0_5_3_2  1
 UP BND       zhead_0_5_3_3  1
 UP BND       zhead_0_5_3_4  1
 UP BND       zhead_0_5_3_5  1
 UP BND       zhead_0_5_4_2  1
 UP BND       zhead_0_5_4_3  1
 UP BND       zhead_0_5_4_4  1
 UP BND       zhead_0_5_4_5  1
 UP BND       zhead_0_5_4_6  1
 UP BND       zhead_0_5_5_3  1
 UP BND       zhead_0_5_5_4  1
 UP BND       zhead_0_5_5_5  1
 UP BND       zhead_0_5_5_6  1
 UP BND       zhead_0_5_5_7  1
 UP BND       zhead_0_5_6_4  1
 UP BND       zhead_0_5_6_5  1
 UP BND       zhead_0_5_6_6  1
 UP BND       zhead_0_5_6_7  1
 UP BND       zhead_0_5_6_8  1
 UP BND       zhead_0_5_7_5  1
 UP BND       zhead_0_5_7_6  1
 UP BND       zhead_0_5_7_7  1
 UP BND       zhead_0_5_7_8  1
 UP BND       zhead_0_5_7_9  1
 UP BND       zhead_0_5_8_6  1
 UP BND       zhead_0_5_8_7  1
 UP BND       zhead_0_5_8_8  1
 UP BND       zhead_0_5_8_9  1
 UP BND       zhead_0_5_8_10  1
 UP BND       zhead_0_5_9_7  1
 UP BND       zhead_0_5_9_8  1
 UP BND       zhead_0_5_9_9  1
 UP BND       zhead_0_5_9_10  1
 UP BND       zhead_0_5_9_11  1
 UP BND       zhead_0_5_10_0  1
 UP BND       zhead_0_5_10_8  1
 UP BND       zhead_0_5_10_9  1
 UP BND       zhead_0_5_10_10  1
 UP BND       zhead_0_5_10_11  1
 UP BND       zhead_0_5_11_0  1
 UP BND       zhead_0_5_11_1  1
 UP BND       zhead_0_5_11_9  1
 UP BND       zhead_0_5_11_10  1
 UP BND       zhead_0_5_11_11  1
 UP BND       dpsiabs_0_5  1.0471975511965976
 UP BND       zhead_0_6_0_0  1
 UP BND       zhead_0_6_0_1  1
 UP BND       zhead_0_6_0_2  1
 UP BND       zhead_0_6_0_10  1
 UP BND       zhead_0_6_0_11  1
 UP BND       zhead_0_6_1_0  1
 UP BND       zhead_0_6_1_1  1
 UP BND       zhead_0_6_1_2  1
 UP BND       zhead_0_6_1_3  1
 UP BND       zhead_0_6_1_11  1
 UP BND       zhead_0_6_2_0  1
 UP BND       zhead_0_6_2_1  1
 UP BND       zhead_0_6_2_2  1
 UP BND       zhead_0_6_2_3  1
 UP BND       zhead_0_6_2_4  1
 UP BND       zhead_0_6_3_1  1
 UP BND       zhead_0_6_3_2  1
 UP BND       zhead_0_6_3_3  1
 UP BND       zhead_0_6_3_4  1
 UP BND       zhead_0_6_3_5  1
 UP BND       zhead_0_6_4_2  1
 UP BND       zhead_0_6_4_3  1
 UP BND       zhead_0_6_4_4  1
 UP BND       zhead_0_6_4_5  1
 UP BND       zhead_0_6_4_6  1
 UP BND       zhead_0_6_5_3  1
 UP BND       zhead_0_6_5_4  1
 UP BND       zhead_0_6_5_5  1
 UP BND       zhead_0_6_5_6  1
 UP BND       zhead_0_6_5_7  1
 UP BND       zhead_0_6_6_4  1
 UP BND       zhead_0_6_6_5  1
 UP BND       zhead_0_6_6_6  1
 UP BND       zhead_0_6_6_7  1
 UP BND       zhead_0_6_6_8  1
 UP BND       zhead_0_6_7_5  1
 UP BND       zhead_0_6_7_6  1
 UP BND       zhead_0_6_7_7  1
 UP BND       zhead_0_6_7_8  1
 UP BND       zhead_0_6_7_9  1
 UP BND       zhead_0_6_8_6  1
 UP BND       zhead_0_6_8_7  1
 UP BND       zhead_0_6_8_8  1
 UP BND       zhead_0_6_8_9  1
 UP BND       zhead_0_6_8_10  1
 UP BND       zhead_0_6_9_7  1
 UP BND       zhead_0_6_9_8  1
 UP BND       zhead_0_6_9_9  1
 UP BND       zhead_0_6_9_10  1
 UP BND       zhead_0_6_9_11  1
 UP BND       zhead_0_6_10_0  1
 UP BND       zhead_0_6_10_8  1
 UP BND       zhead_0_6_10_9  1
 UP BND       zhead_0_6_10_10  1
 UP BND       zhead_0_6_10_11  1
 UP BND       zhead_0_6_11_0  1
 UP BND       zhead_0_6_11_1  1
 UP BND       zhead_0_6_11_9  1
 UP BND       zhead_0_6_11_10  1
 UP BND       zhead_0_6_11_11  1
 UP BND       dpsiabs_0_6  1.0471975511965976
 UP BND       zhead_0_7_0_0  1
 UP BND       zhead_0_7_0_1  1
 UP BND       zhead_0_7_0_2  1
 UP BND       zhead_0_7_0_10  1
 UP BND       zhead_0_7_0_11  1
 UP BND       zhead_0_7_1_0  1
 UP BND       zhead_0_7_1_1  1
 UP BND       zhead_0_7_1_2  1
 UP BND       zhead_0_7_1_3  1
 UP BND       zhead_0_7_1_11  1
 UP BND       zhead_0_7_2_0  1
 UP BND       zhead_0_7_2_1  1
 UP BND       zhead_0_7_2_2  1
 UP BND       zhead_0_7_2_3  1
 UP BND       zhead_0_7_2_4  1
 UP BND       zhead_0_7_3_1  1
 UP BND       zhead_0_7_3_2  1
 UP BND       zhead_0_7_3_3  1
 UP BND       zhead_0_7_3_4  1
 UP BND       zhead_0_7_3_5  1
 UP BND       zhead_0_7_4_2  1
 UP BND       zhead_0_7_4_3  1
 UP BND       zhead_0_7_4_4  1
 UP BND       zhead_0_7_4_5  1
 UP BND       zhead_0_7_4_6  1
 UP BND       zhead_0_7_5_3  1
 UP BND       zhead_0_7_5_4  1
 UP BND       zhead_0_7_5_5  1
 UP BND       zhead_0_7_5_6  1
 UP BND       zhead_0_7_5_7  1
 UP BND       zhead_0_7_6_4  1
 UP BND       zhead_0_7_6_5  1
 UP BND       zhead_0_7_6_6  1
 UP BND       zhead_0_7_6_7  1
 UP BND       zhead_0_7_6_8  1
 UP BND       zhead_0_7_7_5  1
 UP BND       zhead_0_7_7_6  1
 UP BND       zhead_0_7_7_7  1
 UP BND       zhead_0_7_7_8  1
 UP BND       zhead_0_7_7_9  1
 UP BND       zhead_0_7_8_6  1
 UP BND       zhead_0_7_8_7  1
 UP BND       zhead_0_7_8_8  1
 UP BND       zhead_0_7_8_9  1
 UP BND       zhead_0_7_8_10  1
 UP BND       zhead_0_7_9_7  1
 UP BND       zhead_0_7_9_8  1
 UP BND       zhead_0_7_9_9  1
 UP BND       zhead_0_7_9_10  1
 UP BND       zhead_0_7_9_11  1
 UP BND       zhead_0_7_10_0  1
 UP BND       zhead_0_7_10_8  1
 UP BND       zhead_0_7_10_9  1
 UP BND       zhead_0_7_10_10  1
 UP BND       zhead_0_7_10_11  1
 UP BND       zhead_0_7_11_0  1
 UP BND       zhead_0_7_11_1  1
 UP BND       zhead_0_7_11_9  1
 UP BND       zhead_0_7_11_10  1
 UP BND       zhead_0_7_11_11  1
 UP BND       dpsiabs_0_7  1.0471975511965976
 UP BND       zhead_0_8_0_0  1
 UP BND       zhead_0_8_0_1  1
 UP BND       zhead_0_8_0_2  1
 UP BND       zhead_0_8_0_10  1
 UP BND       zhead_0_8_0_11  1
 UP BND       zhead_0_8_1_0  1
 UP BND       zhead_0_8_1_1  1
 UP BND       zhead_0_8_1_2  1
 UP BND       zhead_0_8_1_3  1
 UP BND       zhead_0_8_1_11  1
 UP BND       zhead_0_8_2_0  1
 UP BND       zhead_0_8_2_1  1
 UP BND       zhead_0_8_2_2  1
 UP BND       zhead_0_8_2_3  1
 UP BND       zhead_0_8_2_4  1
 UP BND       zhead_0_8_3_1  1
 UP BND       zhead_0_8_3_2  1
 UP BND       zhead_0_8_3_3  1
 UP BND       zhead_0_8_3_4  1
 UP BND       zhead_0_8_3_5  1
 UP BND       zhead_0_8_4_2  1
 UP BND       zhead_0_8_4_3  1
 UP BND       zhead_0_8_4_4  1
 UP BND       zhead_0_8_4_5  1
 UP BND       zhead_0_8_4_6  1
 UP BND       zhead_0_8_5_3  1
 UP BND       zhead_0_8_5_4  1
 UP BND       zhead_0_8_5_5  1
 UP BND       zhead_0_8_5_6  1
 UP BND       zhead_0_8_5_7  1
 UP BND       zhead_0_8_6_4  1
 UP BND       zhead_0_8_6_5  1
 UP BND       zhead_0_8_6_6  1
 UP BND       zhead_0_8_6_7  1
 UP BND       zhead_0_8_6_8  1
 UP BND       zhead_0_8_7_5  1
 UP BND       zhead_0_8_7_6  1
 UP BND       zhead_0_8_7_7  1
 UP BND       zhead_0_8_7_8  1
 UP BND       zhead_0_8_7_9  1
 UP BND       zhead_0_8_8_6  1
 UP BND       zhead_0_8_8_7  1
 UP BND       zhead_0_8_8_8  1
 UP BND       zhead_0_8_8_9  1
 UP BND       zhead_0_8_8_10  1
 UP BND       zhead_0_8_9_7  1
 UP BND       zhead_0_8_9_8  1
 UP BND       zhead_0_8_9_9  1
 UP BND       zhead_0_8_9_10  1
 UP BND       zhead_0_8_9_11  1
 UP BND       zhead_0_8_10_0  1
 UP BND       zhead_0_8_10_8  1
 UP BND       zhead_0_8_10_9  1
 UP BND       zhead_0_8_10_10  1
 UP BND       zhead_0_8_10_11  1
 UP BND       zhead_0_8_11_0  1
 UP BND       zhead_0_8_11_1  1
 UP BND       zhead_0_8_11_9  1
 UP BND       zhead_0_8_11_10  1
 UP BND       zhead_0_8_11_11  1
 UP BND       dpsiabs_0_8  1.0471975511965976
 UP BND       zhead_0_9_0_0  1
 UP BND       zhead_0_9_0_1  1
 UP BND       zhead_0_9_0_2  1
 UP BND       zhead_0_9_0_10  1
 UP BND       zhead_0_9_0_11  1
 UP BND       zhead_0_9_1_0  1
 UP BND       zhead_0_9_1_1  1
 UP BND       zhead_0_9_1_2  1
 UP BND       zhead_0_9_1_3  1
 UP BND       zhead_0_9_1_11  1
 UP BND       zhead_0_9_2_0  1
 UP BND       zhead_0_9_2_1  1
 UP BND       zhead_0_9_2_2  1
 UP BND       zhead_0_9_2_3  1
 UP BND       zhead_0_9_2_4  1
 UP BND       zhead_0_9_3_1  1
 UP BND       zhead_0_9_3_2  1
 UP BND       zhead_0_9_3_3  1
 UP BND       zhead_0_9_3_4  1
 UP BND       zhead_0_9_3_5  1
 UP BND       zhead_0_9_4_2  1
 UP BND       zhead_0_9_4_3  1
 UP BND       zhead_0_9_4_4  1
 UP BND       zhead_0_9_4_5  1
 UP BND       zhead_0_9_4_6  1
 UP BND       zhead_0_9_5_3  1
 UP BND       zhead_0_9_5_4  1
 UP BND       zhead_0_9_5_5  1
 UP BND       zhead_0_9_5_6  1
 UP BND       zhead_0_9_5_7  1
 UP BND       zhead_0_9_6_4  1
 UP BND       zhead_0_9_6_5  1
 UP BND       zhead_0_9_6_6  1
 UP BND       zhead_0_9_6_7  1
 UP BND       zhead_0_9_6_8  1
 UP BND       zhead_0_9_7_5  1
 UP BND       zhead_0_9_7_6  1
 UP BND       zhead_0_9_7_7  1
 UP BND       zhead_0_9_7_8  1
 UP BND       zhead_0_9_7_9  1
 UP BND       zhead_0_9_8_6  1
 UP BND       zhead_0_9_8_7  1
 UP BND       zhead_0_9_8_8  1
 UP BND       zhead_0_9_8_9  1
 UP BND       zhead_0_9_8_10  1
 UP BND       zhead_0_9_9_7  1
 UP BND       zhead_0_9_9_8  1
 UP BND       zhead_0_9_9_9  1
 UP BND       zhead_0_9_9_10  1
 UP BND       zhead_0_9_9_11  1
 UP BND       zhead_0_9_10_0  1
 UP BND       zhead_0_9_10_8  1
 UP BND       zhead_0_9_10_9  1
 UP BND       zhead_0_9_10_10  1
 UP BND       zhead_0_9_10_11  1
 UP BND       zhead_0_9_11_0  1
 UP BND       zhead_0_9_11_1  1
 UP BND       zhead_0_9_11_9  1
 UP BND       zhead_0_9_11_10  1
 UP BND       zhead_0_9_11_11  1
 UP BND       dpsiabs_0_9  1.0471975511965976
 UP BND       zhead_0_10_0_0  1
 UP BND       zhead_0_10_0_1  1
 UP BND       zhead_0_10_0_2  1
 UP BND       zhead_0_10_0_10  1
 UP BND       zhead_0_10_0_11  1
 UP BND       zhead_0_10_1_0  1
 UP BND       zhead_0_10_1_1  1
 UP BND       zhead_0_10_1_2  1
 UP BND       zhead_0_10_1_3  1
 UP BND       zhead_0_10_1_11  1
 UP BND       zhead_0_10_2_0  1
 UP BND       zhead_0_10_2_1  1
 UP BND       zhead_0_10_2_2  1
 UP BND       zhead_0_10_2_3  1
 UP BND       zhead_0_10_2_4  1
 UP BND       zhead_0_10_3_1  1
 UP BND       zhead_0_10_3_2  1
 UP BND       zhead_0_10_3_3  1
 UP BND       zhead_0_10_3_4  1
 UP BND       zhead_0_10_3_5  1
 UP BND       zhead_0_10_4_2  1
 UP BND       zhead_0_10_4_3  1
 UP BND       zhead_0_10_4_4  1
 UP BND       zhead_0_10_4_5  1
 UP BND       zhead_0_10_4_6  1
 UP BND       zhead_0_10_5_3  1
 UP BND       zhead_0_10_5_4  1
 UP BND       zhead_0_10_5_5  1
 UP BND       zhead_0_10_5_6  1
 UP BND       zhead_0_10_5_7  1
 UP BND       zhead_0_10_6_4  1
 UP BND       zhead_0_10_6_5  1
 UP BND       zhead_0_10_6_6  1
 UP BND       zhead_0_10_6_7  1
 UP BND       zhead_0_10_6_8  1
 UP BND       zhead_0_10_7_5  1
 UP BND       zhead_0_10_7_6  1
 UP BND       zhead_0_10_7_7  1
 UP BND       zhead_0_10_7_8  1
 UP BND       zhead_0_10_7_9  1
 UP BND       zhead_0_10_8_6  1
 UP BND       zhead_0_10_8_7  1
 UP BND       zhead_0_10_8_8  1
 UP BND       zhead_0_10_8_9  1
 UP BND       zhead_0_10_8_10  1
 UP BND       zhead_0_10_9_7  1
 UP BND       zhead_0_10_9_8  1
 UP BND       zhead_0_10_9_9  1
 UP BND       zhead_0_10_9_10  1
 UP BND       zhead_0_10_9_11  1
 UP BND       zhead_0_10_10_0  1
 UP BND       zhead_0_10_10_8  1
 UP BND       zhead_0_10_10_9  1
 UP BND       zhead_0_10_10_10  1
 UP BND       zhead_0_10_10_11  1
 UP BND       zhead_0_10_11_0  1
 UP BND       zhead_0_10_11_1  1
 UP BND       zhead_0_10_11_9  1
 UP BND       zhead_0_10_11_10  1
 UP BND       zhead_0_10_11_11  1
 UP BND       dpsiabs_0_10  1.0471975511965976
 UP BND       zhead_0_11_0_0  1
 UP BND       zhead_0_11_0_1  1
 UP BND       zhead_0_11_0_2  1
 UP BND       zhead_0_11_0_10  1
 UP BND       zhead_0_11_0_11  1
 UP BND       zhead_0_11_1_0  1
 UP BND       zhead_0_11_1_1  1
 UP BND       zhead_0_11_1_2  1
 UP BND       zhead_0_11_1_3  1
 UP BND       zhead_0_11_1_11  1
 UP BND       zhead_0_11_2_0  1
 UP BND       zhead_0_11_2_1  1
 UP BND       zhead_0_11_2_2  1
 UP BND       zhead_0_11_2_3  1
 UP BND       zhead_0_11_2_4  1
 UP BND       zhead_0_11_3_1  1
 UP BND       zhead_0_11_3_2  1
 UP BND       zhead_0_11_3_3  1
 UP BND       zhead_0_11_3_4  1
 UP BND       zhead_0_11_3_5  1
 UP BND       zhead_0_11_4_2  1
 UP BND       zhead_0_11_4_3  1
 UP BND       zhead_0_11_4_4  1
 UP BND       zhead_0_11_4_5  1
 UP BND       zhead_0_11_4_6  1
 UP BND       zhead_0_11_5_3  1
 UP BND       zhead_0_11_5_4  1
 UP BND       zhead_0_11_5_5  1
 UP BND       zhead_0_11_5_6  1
 UP BND       zhead_0_11_5_7  1
 UP BND       zhead_0_11_6_4  1
 UP BND       zhead_0_11_6_5  1
 UP BND       zhead_0_11_6_6  1
 UP BND       zhead_0_11_6_7  1
 UP BND       zhead_0_11_6_8  1
 UP BND       zhead_0_11_7_5  1
 UP BND       zhead_0_11_7_6  1
 UP BND       zhead_0_11_7_7  1
 UP BND       zhead_0_11_7_8  1
 UP BND       zhead_0_11_7_9  1
 UP BND       zhead_0_11_8_6  1
 UP BND       zhead_0_11_8_7  1
 UP BND       zhead_0_11_8_8  1
 UP BND       zhead_0_11_8_9  1
 UP BND       zhead_0_11_8_10  1
 UP BND       zhead_0_11_9_7  1
 UP BND       zhead_0_11_9_8  1
 UP BND       zhead_0_11_9_9  1
 UP BND       zhead_0_11_9_10  1
 UP BND       zhead_0_11_9_11  1
 UP BND       zhead_0_11_10_0  1
 UP BND       zhead_0_11_10_8  1
 UP BND       zhead_0_11_10_9  1
 UP BND       zhead_0_11_10_10  1
 UP BND       zhead_0_11_10_11  1
 UP BND       zhead_0_11_11_0  1
 UP BND       zhead_0_11_11_1  1
 UP BND       zhead_0_11_11_9  1
 UP BND       zhead_0_11_11_10  1
 UP BND       zhead_0_11_11_11  1
 UP BND       dpsiabs_0_11  1.0471975511965976
 UP BND       zhead_1_0_7_5  1
 UP BND       zhead_1_0_7_6  1
 UP BND       zhead_1_0_7_7  1
 UP BND       zhead_1_0_7_8  1
 UP BND       zhead_1_0_7_9  1
 UP BND       dpsiabs_1_0  1.0471975511965976
 UP BND       zhead_1_1_0_0  1
 UP BND       zhead_1_1_0_1  1
 UP BND       zhead_1_1_0_2  1
 UP BND       zhead_1_1_0_10  1
 UP BND       zhead_1_1_0_11  1
 UP BND       zhead_1_1_1_0  1
 UP BND       zhead_1_1_1_1  1
 UP BND       zhead_1_1_1_2  1
 UP BND       zhead_1_1_1_3  1
 UP BND       zhead_1_1_1_11  1
 UP BND       zhead_1_1_2_0  1
 UP BND       zhead_1_1_2_1  1
 UP BND       zhead_1_1_2_2  1
 UP BND       zhead_1_1_2_3  1
 UP BND       zhead_1_1_2_4  1
 UP BND       zhead_1_1_3_1  1
 UP BND       zhead_1_1_3_2  1
 UP BND       zhead_1_1_3_3  1
 UP BND       zhead_1_1_3_4  1
 UP BND       zhead_1_1_3_5  1
 UP BND       zhead_1_1_4_2  1
 UP BND       zhead_1_1_4_3  1
 UP BND       zhead_1_1_4_4  1
 UP BND       zhead_1_1_4_5  1
 UP BND       zhead_1_1_4_6  1
 UP BND       zhead_1_1_5_3  1
 UP BND       zhead_1_1_5_4  1
 UP BND       zhead_1_1_5_5  1
 UP BND       zhead_1_1_5_6  1
 UP BND       zhead_1_1_5_7  1
 UP BND       zhead_1_1_6_4  1
 UP BND       zhead_1_1_6_5  1
 UP BND       zhead_1_1_6_6  1
 UP BND       zhead_1_1_6_7  1
 UP BND       zhead_1_1_6_8  1
 UP BND       zhead_1_1_7_5  1
 UP BND       zhead_1_1_7_6  1
 UP BND       zhead_1_1_7_7  1
 UP BND       zhead_1_1_7_8  1
 UP BND       zhead_1_1_7_9  1
 UP BND       zhead_1_1_8_6  1
 UP BND       zhead_1_1_8_7  1
 UP BND       zhead_1_1_8_8  1
 UP BND       zhead_1_1_8_9  1
 UP BND       zhead_1_1_8_10  1
 UP BND       zhead_1_1_9_7  1
 UP BND       zhead_1_1_9_8  1
 UP BND       zhead_1_1_9_9  1
 UP BND       zhead_1_1_9_10  1
 UP BND       zhead_1_1_9_11  1
 UP BND       zhead_1_1_10_0  1
 UP BND       zhead_1_1_10_8  1
 UP BND       zhead_1_1_10_9  1
 UP BND       zhead_1_1_10_10  1
 UP BND       zhead_1_1_10_11  1
 UP BND       zhead_1_1_11_0  1
 UP BND       zhead_1_1_11_1  1
 UP BND       zhead_1_1_11_9  1
 UP BND       zhead_1_1_11_10  1
 UP BND       zhead_1_1_11_11  1
 UP BND       dpsiabs_1_1  1.0471975511965976
 UP BND       zhead_1_2_0_0  1
 UP BND       zhead_1_2_0_1  1
 UP BND       zhead_1_2_0_2  1
 UP BND       zhead_1_2_0_10  1
 UP BND       zhead_1_2_0_11  1
 UP BND       zhead_1_2_1_0  1
 UP BND       zhead_1_2_1_1  1
 UP BND       zhead_1_2_1_2  1
 UP BND       zhead_1_2_1_3  1
 UP BND       zhead_1_2_1_11  1
 UP BND       zhead_1_2_2_0  1
 UP BND       zhead_1_2_2_1  1
 UP BND       zhead_1_2_2_2  1
 UP BND       zhead_1_2_2_3  1
 UP BND       zhead_1_2_2_4  1
 UP BND       zhead_1_2_3_1  1
 UP BND       zhead_1_2_3_2  1
 UP BND       zhead_1_2_3_3  1
 UP BND       zhead_1_2_3_4  1
 UP BND       zhead_1_2_3_5  1
 UP BND       zhead_1_2_4_2  1
 UP BND       zhead_1_2_4_3  1
 UP BND       zhead_1_2_4_4  1
 UP BND       zhead_1_2_4_5  1
 UP BND       zhead_1_2_4_6  1
 UP BND       zhead_1_2_5_3  1
 UP BND       zhead_1_2_5_4  1
 UP BND       zhead_1_2_5_5  1
 UP BND       zhead_1_2_5_6  1
 UP BND       zhead_1_2_5_7  1
 UP BND       zhead_1_2_6_4  1
 UP BND       zhead_1_2_6_5  1
 UP BND       zhead_1_2_6_6  1
 UP BND       zhead_1_2_6_7  1
 UP BND       zhead_1_2_6_8  1
 UP BND       zhead_1_2_7_5  1
 UP BND       zhead_1_2_7_6  1
 UP BND       zhead_1_2_7_7  1
 UP BND       zhead_1_2_7_8  1
 UP BND       zhead_1_2_7_9  1
 UP BND       zhead_1_2_8_6  1
 UP BND       zhead_1_2_8_7  1
 UP BND       zhead_1_2_8_8  1
 UP BND       zhead_1_2_8_9  1
 UP BND       zhead_1_2_8_10  1
 UP BND       zhead_1_2_9_7  1
 UP BND       zhead_1_2_9_8  1
 UP BND       zhead_1_2_9_9  1
 UP BND       zhead_1_2_9_10  1
 UP BND       zhead_1_2_9_11  1
 UP BND       zhead_1_2_10_0  1
 UP BND       zhead_1_2_10_8  1
 UP BND       zhead_1_2_10_9  1
 UP BND       zhead_1_2_10_10  1
 UP BND       zhead_1_2_10_11  1
 UP BND       zhead_1_2_11_0  1
 UP BND       zhead_1_2_11_1  1
 UP BND       zhead_1_2_11_9  1
 UP BND       zhead_1_2_11_10  1
 UP BND       zhead_1_2_11_11  1
 UP BND       dpsiabs_1_2  1.0471975511965976
 UP BND       zhead_1_3_0_0  1
 UP BND       zhead_1_3_0_1  1
 UP BND       zhead_1_3_0_2  1
 UP BND       zhead_1_3_0_10  1
 UP BND       zhead_1_3_0_11  1
 UP BND       zhead_1_3_1_0  1
 UP BND       zhead_1_3_1_1  1
 UP BND       zhead_1_3_1_2  1
 UP BND       zhead_1_3_1_3  1
 UP BND       zhead_1_3_1_11  1
 UP BND       zhead_1_3_2_0  1
 UP BND       zhead_1_3_2_1  1
 UP BND       zhead_1_3_2_2  1
 UP BND       zhead_1_3_2_3  1
 UP BND       zhead_1_3_2_4  1
 UP BND       zhead_1_3_3_1  1
 UP BND       zhead_1_3_3_2  1
 UP BND       zhead_1_3_3_3  1
 UP BND       zhead_1_3_3_4  1
 UP BND       zhead_1_3_3_5  1
 UP BND       zhead_1_3_4_2  1
 UP BND       zhead_1_3_4_3  1
 UP BND       zhead_1_3_4_4  1
 UP BND       zhead_1_3_4_5  1
 UP BND       zhead_1_3_4_6  1
 UP BND       zhead_1_3_5_3  1
 UP BND       zhead_1_3_5_4  1
 UP BND       zhead_1_3_5_5  1
 UP BND       zhead_1_3_5_6  1
 UP BND       zhead_1_3_5_7  1
 UP BND       zhead_1_3_6_4  1
 UP BND       zhead_1_3_6_5  1
 UP BND       zhead_1_3_6_6  1
 UP BND       zhead_1_3_6_7  1
 UP BND       zhead_1_3_6_8  1
 UP BND       zhead_1_3_7_5  1
 UP BND       zhead_1_3_7_6  1
 UP BND       zhead_1_3_7_7  1
 UP BND       zhead_1_3_7_8  1
 UP BND       zhead_1_3_7_9  1
 UP BND       zhead_1_3_8_6  1
 UP BND       zhead_1_3_8_7  1
 UP BND       zhead_1_3_8_8  1
 UP BND       zhead_1_3_8_9  1
 UP BND       zhead_1_3_8_10  1
 UP BND       zhead_1_3_9_7  1
 UP BND       zhead_1_3_9_8  1
 UP BND       zhead_1_3_9_9  1
 UP BND       zhead_1_3_9_10  1
 UP BND       zhead_1_3_9_11  1
 UP BND       zhead_1_3_10_0  1
 UP BND       zhead_1_3_10_8  1
 UP BND       zhead_1_3_10_9  1
 UP BND       zhead_1_3_10_10  1
 UP BND       zhead_1_3_10_11  1
 UP BND       zhead_1_3_11_0  1
 UP BND       zhead_1_3_11_1  1
 UP BND       zhead_1_3_11_9  1
 UP BND       zhead_1_3_11_10  1
 UP BND       zhead_1_3_11_11  1
 UP BND       dpsiabs_1_3  1.0471975511965976
 UP BND       zhead_1_4_0_0  1
 UP BND       zhead_1_4_0_1  1
 UP BND       zhead_1_4_0_2  1
 UP BND       zhead_1_4_0_10  1
 UP BND       zhead_1_4_0_11  1
 UP BND       zhead_1_4_1_0  1
 UP BND       zhead_1_4_1_1  1
 UP BND       zhead_1_4_1_2  1
 UP BND       zhead_1_4_1_3  1
 UP BND       zhead_1_4_1_11  1
 UP BND       zhead_1_4_2_0  1
 UP BND       zhead_1_4_2_1  1
 UP BND       zhead_1_4_2_2  1
 UP BND       zhead_1_4_2_3  1
 UP BND       zhead_1_4_2_4  1
 UP BND       zhead_1_4_3_1  1
 UP BND       zhead_1_4_3_2  1
 UP BND       zhead_1_4_3_3  1
 UP BND       zhead_1_4_3_4  1
 UP BND       zhead_1_4_3_5  1
 UP BND       zhead_1_4_4_2  1
 UP BND       zhead_1_4_4_3  1
 UP BND       zhead_1_4_4_4  1
 UP BND       zhead_1_4_4_5  1
 UP BND       zhead_1_4_4_6  1
 UP BND       zhead_1_4_5_3  1
 UP BND       zhead_1_4_5_4  1
 UP BND       zhead_1_4_5_5  1
 UP BND       zhead_1_4_5_6  1
 UP BND       zhead_1_4_5_7  1
 UP BND       zhead_1_4_6_4  1
 UP BND       zhead_1_4_6_5  1
 UP BND       zhead_1_4_6_6  1
 UP BND       zhead_1_4_6_7  1
 UP BND       zhead_1_4_6_8  1
 UP BND       zhead_1_4_7_5  1
 UP BND       zhead_1_4_7_6  1
 UP BND       zhead_1_4_7_7  1
 UP BND       zhead_1_4_7_8  1
 UP BND       zhead_1_4_7_9  1
 UP BND       zhead_1_4_8_6  1
 UP BND       zhead_1_4_8_7  1
 UP BND       zhead_1_4_8_8  1
 UP BND       zhead_1_4_8_9  1
 UP BND       zhead_1_4_8_10  1
 UP BND       zhead_1_4_9_7  1
 UP BND       zhead_1_4_9_8  1
 UP BND       zhead_1_4_9_9  1
 UP BND       zhead_1_4_9_10  1
 UP BND       zhead_1_4_9_11  1
 UP BND       zhead_1_4_10_0  1
 UP BND       zhead_1_4_10_8  1
 UP BND       zhead_1_4_10_9  1
 UP BND       zhead_1_4_10_10  1
 UP BND       zhead_1_4_10_11  1
 UP BND       zhead_1_4_11_0  1
 UP BND       zhead_1_4_11_1  1
 UP BND       zhead_1_4_11_9  1
 UP BND       zhead_1_4_11_10  1
 UP BND       zhead_1_4_11_11  1
 UP BND       dpsiabs_1_4  1.0471975511965976
 UP BND       zhead_1_5_0_0  1
 UP BND       zhead_1_5_0_1  1
 UP BND       zhead_1_5_0_2  1
 UP BND       zhead_1_5_0_10  1
 UP BND       zhead_1_5_0_11  1
 UP BND       zhead_1_5_1_0  1
 UP BND       zhead_1_5_1_1  1
 UP BND       zhead_1_5_1_2  1
 UP BND       zhead_1_5_1_3  1
 UP BND       zhead_1_5_1_11  1
 UP BND       zhead_1_5_2_0  1
 UP BND       zhead_1_5_2_1  1
 UP BND       zhead_1_5_2_2  1
 UP BND       zhead_1_5_2_3  1
 UP BND       zhead_1_5_2_4  1
 UP BND       zhead_1_5_3_1  1
 UP BND       zhead_1_5_3_2  1
 UP BND       zhead_1_5_3_3  1
 UP BND       zhead_1_5_3_4  1
 UP BND       zhead_1_5_3_5  1
 UP BND       zhead_1_5_4_2  1
 UP BND       zhead_1_5_4_3  1
 UP BND       zhead_1_5_4_4  1
 UP BND       zhead_1_5_4_5  1
 UP BND       zhead_1_5_4_6  1
 UP BND       zhead_1_5_5_3  1
 UP BND       zhead_1_5_5_4  1
 UP BND       zhead_1_5_5_5  1
 UP BND       zhead_1_5_5_6  1
 UP BND       zhead_1_5_5_7  1
 UP BND       zhead_1_5_6_4  1
 UP BND       zhead_1_5_6_5  1
 UP BND       zhead_1_5_6_6  1
 UP BND       zhead_1_5_6_7  1
 UP BND       zhead_1_5_6_8  1
 UP BND       zhead_1_5_7_5  1
 UP BND       zhead_1_5_7_6  1
 UP BND       zhead_1_5_7_7  1
 UP BND       zhead_1_5_7_8  1
 UP BND       zhead_1_5_7_9  1
 UP BND       zhead_1_5_8_6  1
 UP BND       zhead_1_5_8_7  1
 UP BND       zhead_1_5_8_8  1
 UP BND       zhead_1_5_8_9  1
 UP BND       zhead_1_5_8_10  1
 UP BND       zhead_1_5_9_7  1
 UP BND       zhead_1_5_9_8  1
 UP BND       zhead_1_5_9_9  1
 UP BND       zhead_1_5_9_10  1
 UP BND       zhead_1_5_9_11  1
 UP BND       zhead_1_5_10_0  1
 UP BND       zhead_1_5_10_8  1
 UP BND       zhead_1_5_10_9  1
 UP BND       zhead_1_5_10_10  1
 UP BND       zhead_1_5_10_11  1
 UP BND       zhead_1_5_11_0  1
 UP BND       zhead_1_5_11_1  1
 UP BND       zhead_1_5_11_9  1
 UP BND       zhead_1_5_11_10  1
 UP BND       zhead_1_5_11_11  1
 UP BND       dpsiabs_1_5  1.0471975511965976
 UP BND       zhead_1_6_0_0  1
 UP BND       zhead_1_6_0_1  1
 UP BND       zhead_1_6_0_2  1
 UP BND       zhead_1_6_0_10  1
 UP BND       zhead_1_6_0_11  1
 UP BND       zhead_1_6_1_0  1
 UP BND       zhead_1_6_1_1  1
 UP BND       zhead_1_6_1_2  1
 UP BND       zhead_1_6_1_3  1
 UP BND       zhead_1_6_1_11  1
 UP BND       zhead_1_6_2_0  1
 UP BND       zhead_1_6_2_1  1
 UP BND       zhead_1_6_2_2  1
 UP BND       zhead_1_6_2_3  1
 UP BND       zhead_1_6_2_4  1
 UP BND       zhead_1_6_3_1  1
 UP BND       zhead_1_6_3_2  1
 UP BND       zhead_1_6_3_3  1
 UP BND       zhead_1_6_3_4  1
 UP BND       zhead_1_6_3_5  1
 UP BND       zhead_1_6_4_2  1
 UP BND       zhead_1_6_4_3  1
 UP BND       zhead_1_6_4_4  1
 UP BND       zhead_1_6_4_5  1
 UP BND       zhead_1_6_4_6  1
 UP BND       zhead_1_6_5_3  1
 UP BND       zhead_1_6_5_4  1
 UP BND       zhead_1_6_5_5  1
 UP BND       zhead_1_6_5_6  1
 UP BND       zhead_1_6_5_7  1
 UP BND       zhead_1_6_6_4  1
 UP BND       zhead_1_6_6_5  1
 UP BND       zhead_1_6_6_6  1
 UP BND       zhead_1_6_6_7  1
 UP BND       zhead_1_6_6_8  1
 UP BND       zhead_1_6_7_5  1
 UP BND       zhead_1_6_7_6  1
 UP BND       zhead_1_6_7_7  1
 UP BND       zhead_1_6_7_8  1
 UP BND       zhead_1_6_7_9  1
 UP BND       zhead_1_6_8_6  1
 UP BND       zhead_1_6_8_7  1
 UP BND       zhead_1_6_8_8  1
 UP BND       zhead_1_6_8_9  1
 UP BND       zhead_1_6_8_10  1
 UP BND       zhead_1_6_9_7  1
 UP BND       zhead_1_6_9_8  1
 UP BND       zhead_1_6_9_9  1
 UP BND       zhead_1_6_9_10  1
 UP BND       zhead_1_6_9_11  1
 UP BND       zhead_1_6_10_0  1
 UP BND       zhead_1_6_10_8  1
 UP BND       zhead_1_6_10_9  1
 UP BND       zhead_1_6_10_10  1
 UP BND       zhead_1_6_10_11  1
 UP BND       zhead_1_6_11_0  1
 UP BND       zhead_1_6_11_1  1
 UP BND       zhead_1_6_11_9  1
 UP BND       zhead_1_6_11_10  1
 UP BND       zhead_1_6_11_11  1
 UP BND       dpsiabs_1_6  1.0471975511965976
 UP BND       zhead_1_7_0_0  1
 UP BND       zhead_1_7_0_1  1
 UP BND       zhead_1_7_0_2  1
 UP BND       zhead_1_7_0_10  1
 UP BND       zhead_1_7_0_11  1
 UP BND       zhead_1_7_1_0  1
 UP BND       zhead_1_7_1_1  1
 UP BND       zhead_1_7_1_2  1
 UP BND       zhead_1_7_1_3  1
 UP BND       zhead_1_7_1_11  1
 UP BND       zhead_1_7_2_0  1
 UP BND       zhead_1_7_2_1  1
 UP BND       zhead_1_7_2_2  1
 UP BND       zhead_1_7_2_3  1
 UP BND       zhead_1_7_2_4  1
 UP BND       zhead_1_7_3_1  1
 UP BND       zhead_1_7_3_2  1
 UP BND       zhead_1_7_3_3  1
 UP BND       zhead_1_7_3_4  1
 UP BND       zhead_1_7_3_5  1
 UP BND       zhead_1_7_4_2  1
 UP BND       zhead_1_7_4_3  1
 UP BND       zhead_1_7_4_4  1
 UP BND       zhead_1_7_4_5  1
 UP BND       zhead_1_7_4_6  1
 UP BND       zhead_1_7_5_3  1
 UP BND       zhead_1_7_5_4  1
 UP BND       zhead_1_7_5_5  1
 UP BND       zhead_1_7_5_6  1
 UP BND       zhead_1_7_5_7  1
 UP BND       zhead_1_7_6_4  1
 UP BND       zhead_1_7_6_5  1
 UP BND       zhead_1_7_6_6  1
 UP BND       zhead_1_7_6_7  1
 UP BND       zhead_1_7_6_8  1
 UP BND       zhead_1_7_7_5  1
 UP BND       zhead_1_7_7_6  1
 UP BND       zhead_1_7_7_7  1
 UP BND       zhead_1_7_7_8  1
 UP BND       zhead_1_7_7_9  1
 UP BND       zhead_1_7_8_6  1
 UP BND       zhead_1_7_8_7  1
 UP BND       zhead_1_7_8_8  1
 UP BND       zhead_1_7_8_9  1
 UP BND       zhead_1_7_8_10  1
 UP BND       zhead_1_7_9_7  1
 UP BND       zhead_1_7_9_8  1
 UP BND       zhead_1_7_9_9  1
 UP BND       zhead_1_7_9_10  1
 UP BND       zhead_1_7_9_11  1
 UP BND       zhead_1_7_10_0  1
 UP BND       zhead_1_7_10_8  1
 UP BND       zhead_1_7_10_9  1
 UP BND       zhead_1_7_10_10  1
 UP BND       zhead_1_7_10_11  1
 UP BND       zhead_1_7_11_0  1
 UP BND       zhead_1_7_11_1  1
 UP BND       zhead_1_7_11_9  1
 UP BND       zhead_1_7_11_10  1
 UP BND       zhead_1_7_11_11  1
 UP BND       dpsiabs_1_7  1.0471975511965976
 UP BND       zhead_1_8_0_0  1
 UP BND       zhead_1_8_0_1  1
 UP BND       zhead_1_8_0_2  1
 UP BND       zhead_1_8_0_10  1
 UP BND       zhead_1_8_0_11  1
 UP BND       zhead_1_8_1_0  1
 UP BND       zhead_1_8_1_1  1
 UP BND       zhead_1_8_1_2  1
 UP BND       zhead_1_8_1_3  1
 UP BND       zhead_1_8_1_11  1
 UP BND       zhead_1_8_2_0  1
 UP BND       zhead_1_8_2_1  1
 UP BND       zhead_1_8_2_2  1
 UP BND       zhead_1_8_2_3  1
 UP BND       zhead_1_8_2_4  1
 UP BND       zhead_1_8_3_1  1
 UP BND       zhead_1_8_3_2  1
 UP BND       zhead_1_8_3_3  1
 UP BND       zhead_1_8_3_4  1
 UP BND       zhead_1_8_3_5  1
 UP BND       zhead_1_8_4_2  1
 UP BND       zhead_1_8_4_3  1
 UP BND       zhead_1_8_4_4  1
 UP BND       zhead_1_8_4_5  1
 UP BND       zhead_1_8_4_6  1
 UP BND       zhead_1_8_5_3  1
 UP BND       zhead_1_8_5_4  1
 UP BND       zhead_1_8_5_5  1
 UP BND       zhead_1_8_5_6  1
 UP BND       zhead_1_8_5_7  1
 UP BND       zhead_1_8_6_4  1
 UP BND       zhead_1_8_6_5  1
 UP BND       zhead_1_8_6_6  1
 UP BND       zhead_1_8_6_7  1
 UP BND       zhead_1_8_6_8  1
 UP BND       zhead_1_8_7_5  1
 UP BND       zhead_1_8_7_6  1
 UP BND       zhead_1_8_7_7  1
 UP BND       zhead_1_8_7_8  1
 UP BND       zhead_1_8_7_9  1
 UP BND       zhead_1_8_8_6  1
 UP BND       zhead_1_8_8_7  1
 UP BND       zhead_1_8_8_8  1
 UP BND       zhead_1_8_8_9  1
 UP BND       zhead_1_8_8_10  1
 UP BND       zhead_1_8_9_7  1
 UP BND       zhead_1_8_9_8  1
 UP BND       zhead_1_8_9_9  1
 UP BND       zhead_1_8_9_10  1
 UP BND       zhead_1_8_9_11  1
 UP BND       zhead_1_8_10_0  1
 UP BND       zhead_1_8_10_8  1
 UP BND       zhead_1_8_10_9  1
 UP BND       zhead_1_8_10_10  1
 UP BND       zhead_1_8_10_11  1
 UP BND       zhead_1_8_11_0  1
 UP BND       zhead_1_8_11_1  1
 UP BND       zhead_1_8_11_9  1
 UP BND       zhead_1_8_11_10  1
 UP BND       zhead_1_8_11_11  1
 UP BND       dpsiabs_1_8  1.0471975511965976
 UP BND       zhead_1_9_0_0  1
 UP BND       zhead_1_9_0_1  1
 UP BND       zhead_1_9_0_2  1
 UP BND       zhead_1_9_0_10  1
 UP BND       zhead_1_9_0_11  1
 UP BND       zhead_1_9_1_0  1
 UP BND       zhead_1_9_1_1  1
 UP BND       zhead_1_9_1_2  1
 UP BND       zhead_1_9_1_3  1
 UP BND       zhead_1_9_1_11  1
 UP BND       zhead_1_9_2_0  1
 UP BND       zhead_1_9_2_1  1
 UP BND       zhead_1_9_2_2  1
 UP BND       zhead_1_9_2_3  1
 UP BND       zhead_1_9_2_4  1
 UP BND       zhead_1_9_3_1  1
 UP BND       zhead_1_9_3_2  1
 UP BND       zhead_1_9_3_3  1
 UP BND       zhead_1_9_3_4  1
 UP BND       zhead_1_9_3_5  1
 UP BND       zhead_1_9_4_2  1
 UP BND       zhead_1_9_4_3  1
 UP BND       zhead_1_9_4_4  1
 UP BND       zhead_1_9_4_5  1
 UP BND       zhead_1_9_4_6  1
 UP BND       zhead_1_9_5_3  1
 UP BND       zhead_1_9_5_4  1
 UP BND       zhead_1_9_5_5  1
 UP BND       zhead_1_9_5_6  1
 UP BND       zhead_1_9_5_7  1
 UP BND       zhead_1_9_6_4  1
 UP BND       zhead_1_9_6_5  1
 UP BND       zhead_1_9_6_6  1
 UP BND       zhead_1_9_6_7  1
 UP BND       zhead_1_9_6_8  1
 UP BND       zhead_1_9_7_5  1
 UP BND       zhead_1_9_7_6  1
 UP BND       zhead_1_9_7_7  1
 UP BND       zhead_1_9_7_8  1
 UP BND       zhead_1_9_7_9  1
 UP BND       zhead_1_9_8_6  1
 UP BND       zhead_1_9_8_7  1
 UP BND       zhead_1_9_8_8  1
 UP BND       zhead_1_9_8_9  1
 UP BND       zhead_1_9_8_10  1
 UP BND       zhead_1_9_9_7  1
 UP BND       zhead_1_9_9_8  1
 UP BND       zhead_1_9_9_9  1
 UP BND       zhead_1_9_9_10  1
 UP BND       zhead_1_9_9_11  1
 UP BND       zhead_1_9_10_0  1
 UP BND       zhead_1_9_10_8  1
 UP BND       zhead_1_9_10_9  1
 UP BND       zhead_1_9_10_10  1
 UP BND       zhead_1_9_10_11  1
 UP BND       zhead_1_9_11_0  1
 UP BND       zhead_1_9_11_1  1
 UP BND       zhead_1_9_11_9  1
 UP BND       zhead_1_9_11_10  1
 UP BND       zhead_1_9_11_11  1
 UP BND       dpsiabs_1_9  1.0471975511965976
 UP BND       zhead_1_10_0_0  1
 UP BND       zhead_1_10_0_1  1
 UP BND       zhead_1_10_0_2  1
 UP BND       zhead_1_10_0_10  1
 UP BND       zhead_1_10_0_11  1
 UP BND       zhead_1_10_1_0  1
 UP BND       zhead_1_10_1_1  1
 UP BND       zhead_1_10_1_2  1
 UP BND       zhead_1_10_1_3  1
 UP BND       zhead_1_10_1_11  1
 UP BND       zhead_1_10_2_0  1
 UP BND       zhead_1_10_2_1  1
 UP BND       zhead_1_10_2_2  1
 UP BND       zhead_1_10_2_3  1
 UP BND       zhead_1_10_2_4  1
 UP BND       zhead_1_10_3_1  1
 UP BND       zhead_1_10_3_2  1
 UP BND       zhead_1_10_3_3  1
 UP BND       zhead_1_10_3_4  1
 UP BND       zhead_1_10_3_5  1
 UP BND       zhead_1_10_4_2  1
 UP BND       zhead_1_10_4_3  1
 UP BND       zhead_1_10_4_4  1
 UP BND       zhead_1_10_4_5  1
 UP BND       zhead_1_10_4_6  1
 UP BND       zhead_1_10_5_3  1
 UP BND       zhead_1_10_5_4  1
 UP BND       zhead_1_10_5_5  1
 UP BND       zhead_1_10_5_6  1
 UP BND       zhead_1_10_5_7  1
 UP BND       zhead_1_10_6_4  1
 UP BND       zhead_1_10_6_5  1
 UP BND       zhead_1_10_6_6  1
 UP BND       zhead_1_10_6_7  1
 UP BND       zhead_1_10_6_8  1
 UP BND       zhead_1_10_7_5  1
 UP BND       zhead_1_10_7_6  1
 UP BND       zhead_1_10_7_7  1
 UP BND       zhead_1_10_7_8  1
 UP BND       zhead_1_10_7_9  1
 UP BND       zhead_1_10_8_6  1
 UP BND       zhead_1_10_8_7  1
 UP BND       zhead_1_10_8_8  1
 UP BND       zhead_1_10_8_9  1
 UP BND       zhead_1_10_8_10  1
 UP BND       zhead_1_10_9_7  1
 UP BND       zhead_1_10_9_8  1
 UP BND       zhead_1_10_9_9  1
 UP BND       zhead_1_10_9_10  1
 UP BND       zhead_1_10_9_11  1
 UP BND       zhead_1_10_10_0  1
 UP BND       zhead_1_10_10_8  1
 UP BND       zhead_1_10_10_9  1
 UP BND       zhead_1_10_10_10  1
 UP BND       zhead_1_10_10_11  1
 UP BND       zhead_1_10_11_0  1
 UP BND       zhead_1_10_11_1  1
 UP BND       zhead_1_10_11_9  1
 UP BND       zhead_1_10_11_10  1
 UP BND       zhead_1_10_11_11  1
 UP BND       dpsiabs_1_10  1.0471975511965976
 UP BND       zhead_1_11_0_0  1
 UP BND       zhead_1_11_0_1  1
 UP BND       zhead_1_11_0_2  1
 UP BND       zhead_1_11_0_10  1
 UP BND       zhead_1_11_0_11  1
 UP BND       zhead_1_11_1_0  1
 UP BND       zhead_1_11_1_1  1
 UP BND       zhead_1_11_1_2  1
 UP BND       zhead_1_11_1_3  1
 UP BND       zhead_1_11_1_11  1
 UP BND       zhead_1_11_2_0  1
 UP BND       zhead_1_11_2_1  1
 UP BND       zhead_1_11_2_2  1
 UP BND       zhead_1_11_2_3  1
 UP BND       zhead_1_11_2_4  1
 UP BND       zhead_1_11_3_1  1
 UP BND       zhead_1_11_3_2  1
 UP BND       zhead_1_11_3_3  1
 UP BND       zhead_1_11_3_4  1
 UP BND       zhead_1_11_3_5  1
 UP BND       zhead_1_11_4_2  1
 UP BND       zhead_1_11_4_3  1
 UP BND       zhead_1_11_4_4  1
 UP BND       zhead_1_11_4_5  1
 UP BND       zhead_1_11_4_6  1
 UP BND       zhead_1_11_5_3  1
 UP BND       zhead_1_11_5_4  1
 UP BND       zhead_1_11_5_5  1
 UP BND       zhead_1_11_5_6  1
 UP BND       zhead_1_11_5_7  1
 UP BND       zhead_1_11_6_4  1
 UP BND       zhead_1_11_6_5  1
 UP BND       zhead_1_11_6_6  1
 UP BND       zhead_1_11_6_7  1
 UP BND       zhead_1_11_6_8  1
 UP BND       zhead_1_11_7_5  1
 UP BND       zhead_1_11_7_6  1
 UP BND       zhead_1_11_7_7  1
 UP BND       zhead_1_11_7_8  1
 UP BND       zhead_1_11_7_9  1
 UP BND       zhead_1_11_8_6  1
 UP BND       zhead_1_11_8_7  1
 UP BND       zhead_1_11_8_8  1
 UP BND       zhead_1_11_8_9  1
 UP BND       zhead_1_11_8_10  1
 UP BND       zhead_1_11_9_7  1
 UP BND       zhead_1_11_9_8  1
 UP BND       zhead_1_11_9_9  1
 UP BND       zhead_1_11_9_10  1
 UP BND       zhead_1_11_9_11  1
 UP BND       zhead_1_11_10_0  1
 UP BND       zhead_1_11_10_8  1
 UP BND       zhead_1_11_10_9  1
 UP BND       zhead_1_11_10_10  1
 UP BND       zhead_1_11_10_11  1
 UP BND       zhead_1_11_11_0  1
 UP BND       zhead_1_11_11_1  1
 UP BND       zhead_1_11_11_9  1
 UP BND       zhead_1_11_11_10  1
 UP BND       zhead_1_11_11_11  1
 UP BND       dpsiabs_1_11  1.0471975511965976
 BV BND       bcon_0_1_0
 BV BND       bcon_0_1_1
 BV BND       bcon_0_1_2
 BV BND       bcon_0_1_3
 BV BND       bcon_0_1_4
 BV BND       bcon_0_1_5
 BV BND       bcon_0_1_6
 BV BND       bcon_0_1_7
 BV BND       bcon_0_1_8
 BV BND       bcon_0_1_9
 BV BND       bcon_0_1_10
 BV BND       bcon_0_1_11
 BV BND       bcon_0_1_12
 BV BND       bsweep_0_1_0_xp
 BV BND       bsweep_0_1_0_yp
 BV BND       bsweep_0_1_1_xp
 BV BND       bsweep_0_1_1_xn
 BV BND       bsweep_0_1_1_yp
 BV BND       bsweep_0_1_1_yn
 BV BND       bsweep_0_1_2_xp
 BV BND       bsweep_0_1_2_xn
 BV BND       bsweep_0_1_2_yp
 BV BND       bsweep_0_1_2_yn
 BV BND       bsweep_0_1_3_xp
 BV BND       bsweep_0_1_3_xn
 BV BND       bsweep_0_1_3_yp
 BV BND       bsweep_0_1_3_yn
 BV BND       bsweep_0_1_4_xp
 BV BND       bsweep_0_1_4_xn
 BV BND       bsweep_0_1_4_yp
 BV BND       bsweep_0_1_4_yn
 BV BND       bsweep_0_1_5_xp
 BV BND       bsweep_0_1_5_xn
 BV BND       bsweep_0_1_5_yp
 BV BND       bsweep_0_1_5_yn
 BV BND       bsweep_0_1_6_xp
 BV BND       bsweep_0_1_6_xn
 BV BND       bsweep_0_1_6_yp
 BV BND       bsweep_0_1_6_yn
 BV BND       bsweep_0_1_7_xp
 BV BND       bsweep_0_1_7_xn
 BV BND       bsweep_0_1_7_yp
 BV BND       bsweep_0_1_7_yn
 BV BND       bsweep_0_1_8_xp
 BV BND       bsweep_0_1_8_xn
 BV BND       bsweep_0_1_8_yp
 BV BND       bsweep_0_1_8_yn
 BV BND       bsweep_0_1_9_xp
 BV BND       bsweep_0_1_9_xn
 BV BND       bsweep_0_1_9_yp
 BV BND       bsweep_0_1_9_yn
 BV BND       bsweep_0_1_10_xp
 BV BND       bsweep_0_1_10_xn
 BV BND       bsweep_0_1_10_yp
 BV BND       bsweep_0_1_10_yn
 BV BND       bsweep_0_1_11_xp
 BV BND       bsweep_0_1_11_xn
 BV BND       bsweep_0_1_11_yp
 BV BND       bsweep_0_1_11_yn
 LO BND       N         3
 UP BND       N         12
 BV BND       btar_0_1
 BV BND       btar_0_2
 BV BND       btar_0_3
 BV BND       btar_0_4
 BV BND       btar_0_5
 BV BND       btar_0_6
 BV BND       btar_0_7
 BV BND       btar_0_8
 BV BND       btar_0_9
 BV BND       btar_0_10
 BV BND       btar_0_11
 BV BND       btar_0_12
 BV BND       btar_1_2
 BV BND       btar_1_3
 BV BND       btar_1_4
 BV BND       btar_1_5
 BV BND       btar_1_6
 BV BND       btar_1_7
 BV BND       btar_1_8
 BV BND       btar_1_9
 BV BND       btar_1_10
 BV BND       btar_1_11
 BV BND       btar_1_12
 BV BND       btar_2_3
 BV BND       btar_2_4
 BV BND       btar_2_5
 BV BND       btar_2_6
 BV BND       btar_2_7
 BV BND       btar_2_8
 BV BND       btar_2_9
 BV BND       btar_2_10
 BV BND       btar_2_11
 BV BND       btar_2_12
 UP BND       aabs_1_0  0.1
 UP BND       aabs_1_1  0.1
 UP BND       aabs_1_2  0.1
 UP BND       aabs_1_3  0.1
 UP BND       aabs_1_4  0.1
 UP BND       aabs_1_5  0.1
 UP BND       aabs_1_6  0.1
 UP BND       aabs_1_7  0.1
 UP BND       aabs_1_8  0.1
 UP BND       aabs_1_9  0.1
 UP BND       aabs_1_10  0.1
 UP BND       aabs_1_11  0.1
ENDATA
