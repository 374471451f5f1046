NAME          gen-r1-t2-o3-4.75x3.5-n12-s1
ROWS
 N  obj
 E  ori_onehot_0_0
 E  ori_onehot_0_1
 E  ori_onehot_0_2
 E  ori_onehot_0_3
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
 E  ori_onehot_1_0
 E  ori_onehot_1_1
 E  ori_onehot_1_2
 E  ori_onehot_1_3
 E  sigma_def_1_0
 E  speed_update_1_0
 E  dx_def_1_0
 E  dy_def_1_0
 L  dyn_x_up_1_0_6
 L  dyn_x_lo_1_0_6
 L  dyn_y_up_1_0_6
 L  dyn_y_lo_1_0_6
 E  sigma_def_1_1
 E  speed_update_1_1
 E  dx_def_1_1
 E  dy_def_1_1
 L  dyn_x_up_1_1_0
 L  dyn_x_lo_1_1_0
 L  dyn_y_up_1_1_0
 L  dyn_y_lo_1_1_0
 L  dyn_x_up_1_1_1
 L  dyn_x_lo_1_1_1
 L  dyn_y_up_1_1_1
 L  dyn_y_lo_1_1_1
 L  dyn_x_up_1_1_2
 L  dyn_x_lo_1_1_2
 L  dyn_y_up_1_1_2
 L  dyn_y_lo_1_1_2
 L  dyn_x_up_1_1_3
 L  dyn_x_lo_1_1_3
 L  dyn_y_up_1_1_3
 L  dyn_y_lo_1_1_3
 L  dyn_x_up_1_1_4
 L  dyn_x_lo_1_1_4
 L  dyn_y_up_1_1_4
 L  dyn_y_lo_1_1_4
 L  dyn_x_up_1_1_5
 L  dyn_x_lo_1_1_5
 L  dyn_y_up_1_1_5
 L  dyn_y_lo_1_1_5
 L  dyn_x_up_1_1_6
 L  dyn_x_lo_1_1_6
 L  dyn_y_up_1_1_6
 L  dyn_y_lo_1_1_6
 L  dyn_x_up_1_1_7
 L  dyn_x_lo_1_1_7
 L  dyn_y_up_1_1_7
 L  dyn_y_lo_1_1_7
 L  dyn_x_up_1_1_8
 L  dyn_x_lo_1_1_8
 L  dyn_y_up_1_1_8
 L  dyn_y_lo_1_1_8
 L  dyn_x_up_1_1_9
 L  dyn_x_lo_1_1_9
 L  dyn_y_up_1_1_9
 L  dyn_y_lo_1_1_9
 L  dyn_x_up_1_1_10
 L  dyn_x_lo_1_1_10
 L  dyn_y_up_1_1_10
 L  dyn_y_lo_1_1_10
 L  dyn_x_up_1_1_11
 L  dyn_x_lo_1_1_11
 L  dyn_y_up_1_1_11
 L  dyn_y_lo_1_1_11
 E  sigma_def_1_2
 E  speed_update_1_2
 E  dx_def_1_2
 E  dy_def_1_2
 L  dyn_x_up_1_2_0
 L  dyn_x_lo_1_2_0
 L  dyn_y_up_1_2_0
 L  dyn_y_lo_1_2_0
 L  dyn_x_up_1_2_1
 L  dyn_x_lo_1_2_1
 L  dyn_y_up_1_2_1
 L  dyn_y_lo_1_2_1
 L  dyn_x_up_1_2_2
 L  dyn_x_lo_1_2_2
 L  dyn_y_up_1_2_2
 L  dyn_y_lo_1_2_2
 L  dyn_x_up_1_2_3
 L  dyn_x_lo_1_2_3
 L  dyn_y_up_1_2_3
 L  dyn_y_lo_1_2_3
 L  dyn_x_up_1_2_4
 L  dyn_x_lo_1_2_4
 L  dyn_y_up_1_2_4
 L  dyn_y_lo_1_2_4
 L  dyn_x_up_1_2_5
 L  dyn_x_lo_1_2_5
 L  dyn_y_up_1_2_5
 L  dyn_y_lo_1_2_5
 L  dyn_x_up_1_2_6
 L  dyn_x_lo_1_2_6
 L  dyn_y_up_1_2_6
 L  dyn_y_lo_1_2_6
 L  dyn_x_up_1_2_7
 L  dyn_x_lo_1_2_7
 L  dyn_y_up_1_2_7
 L  dyn_y_lo_1_2_7
 L  dyn_x_up_1_2_8
 L  dyn_x_lo_1_2_8
 L  dyn_y_up_1_2_8
 L  dyn_y_lo_1_2_8
 L  dyn_x_up_1_2_9
 L  dyn_x_lo_1_2_9
 L  dyn_y_up_1_2_9
 L  dyn_y_lo_1_2_9
 L  dyn_x_up_1_2_10
 L  dyn_x_lo_1_2_10
 L  dyn_y_up_1_2_10
 L  dyn_y_lo_1_2_10
 L  dyn_x_up_1_2_11
 L  dyn_x_lo_1_2_11
 L  dyn_y_up_1_2_11
 L  dyn_y_lo_1_2_11
 E  ori_onehot_2_0
 E  ori_onehot_2_1
 E  ori_onehot_2_2
 E  ori_onehot_2_3
 E  sigma_def_2_0
 E  speed_update_2_0
 E  dx_def_2_0
 E  dy_def_2_0
 L  dyn_x_up_2_0_2
 L  dyn_x_lo_2_0_2
 L  dyn_y_up_2_0_2
 L  dyn_y_lo_2_0_2
 E  sigma_def_2_1
 E  speed_update_2_1
 E  dx_def_2_1
 E  dy_def_2_1
 L  dyn_x_up_2_1_0
 L  dyn_x_lo_2_1_0
 L  dyn_y_up_2_1_0
 L  dyn_y_lo_2_1_0
 L  dyn_x_up_2_1_1
 L  dyn_x_lo_2_1_1
 L  dyn_y_up_2_1_1
 L  dyn_y_lo_2_1_1
 L  dyn_x_up_2_1_2
 L  dyn_x_lo_2_1_2
 L  dyn_y_up_2_1_2
 L  dyn_y_lo_2_1_2
 L  dyn_x_up_2_1_3
 L  dyn_x_lo_2_1_3
 L  dyn_y_up_2_1_3
 L  dyn_y_lo_2_1_3
 L  dyn_x_up_2_1_4
 L  dyn_x_lo_2_1_4
 L  dyn_y_up_2_1_4
 L  dyn_y_lo_2_1_4
 L  dyn_x_up_2_1_5
 L  dyn_x_lo_2_1_5
 L  dyn_y_up_2_1_5
 L  dyn_y_lo_2_1_5
 L  dyn_x_up_2_1_6
 L  dyn_x_lo_2_1_6
 L  dyn_y_up_2_1_6
 L  dyn_y_lo_2_1_6
 L  dyn_x_up_2_1_7
 L  dyn_x_lo_2_1_7
 L  dyn_y_up_2_1_7
 L  dyn_y_lo_2_1_7
 L  dyn_x_up_2_1_8
 L  dyn_x_lo_2_1_8
 L  dyn_y_up_2_1_8
 L  dyn_y_lo_2_1_8
 L  dyn_x_up_2_1_9
 L  dyn_x_lo_2_1_9
 L  dyn_y_up_2_1_9
 L  dyn_y_lo_2_1_9
 L  dyn_x_up_2_1_10
 L  dyn_x_lo_2_1_10
 L  dyn_y_up_2_1_10
 L  dyn_y_lo_2_1_10
 L  dyn_x_up_2_1_11
 L  dyn_x_lo_2_1_11
 L  dyn_y_up_2_1_11
 L  dyn_y_lo_2_1_11
 E  sigma_def_2_2
 E  speed_update_2_2
 E  dx_def_2_2
 E  dy_def_2_2
 L  dyn_x_up_2_2_0
 L  dyn_x_lo_2_2_0
 L  dyn_y_up_2_2_0
 L  dyn_y_lo_2_2_0
 L  dyn_x_up_2_2_1
 L  dyn_x_lo_2_2_1
 L  dyn_y_up_2_2_1
 L  dyn_y_lo_2_2_1
 L  dyn_x_up_2_2_2
 L  dyn_x_lo_2_2_2
 L  dyn_y_up_2_2_2
 L  dyn_y_lo_2_2_2
 L  dyn_x_up_2_2_3
 L  dyn_x_lo_2_2_3
 L  dyn_y_up_2_2_3
 L  dyn_y_lo_2_2_3
 L  dyn_x_up_2_2_4
 L  dyn_x_lo_2_2_4
 L  dyn_y_up_2_2_4
 L  dyn_y_lo_2_2_4
 L  dyn_x_up_2_2_5
 L  dyn_x_lo_2_2_5
 L  dyn_y_up_2_2_5
 L  dyn_y_lo_2_2_5
 L  dyn_x_up_2_2_6
 L  dyn_x_lo_2_2_6
 L  dyn_y_up_2_2_6
 L  dyn_y_lo_2_2_6
 L  dyn_x_up_2_2_7
 L  dyn_x_lo_2_2_7
 L  dyn_y_up_2_2_7
 L  dyn_y_lo_2_2_7
 L  dyn_x_up_2_2_8
 L  dyn_x_lo_2_2_8
 L  dyn_y_up_2_2_8
 L  dyn_y_lo_2_2_8
 L  dyn_x_up_2_2_9
 L  dyn_x_lo_2_2_9
 L  dyn_y_up_2_2_9
 L  dyn_y_lo_2_2_9
 L  dyn_x_up_2_2_10
 L  dyn_x_lo_2_2_10
 L  dyn_y_up_2_2_10
 L  dyn_y_lo_2_2_10
 L  dyn_x_up_2_2_11
 L  dyn_x_lo_2_2_11
 L  dyn_y_up_2_2_11
 L  dyn_y_lo_2_2_11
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
 L  lead_x_up_2_1_0
 L  lead_x_lo_2_1_0
 L  lead_y_up_2_1_0
 L  lead_y_lo_2_1_0
 L  lead_x_up_2_1_1
 L  lead_x_lo_2_1_1
 L  lead_y_up_2_1_1
 L  lead_y_lo_2_1_1
 L  lead_x_up_2_1_2
 L  lead_x_lo_2_1_2
 L  lead_y_up_2_1_2
 L  lead_y_lo_2_1_2
 L  lead_x_up_2_1_3
 L  lead_x_lo_2_1_3
 L  lead_y_up_2_1_3
 L  lead_y_lo_2_1_3
 L  lead_x_up_2_1_4
 L  lead_x_lo_2_1_4
 L  lead_y_up_2_1_4
 L  lead_y_lo_2_1_4
 L  lead_x_up_2_1_5
 L  lead_x_lo_2_1_5
 L  lead_y_up_2_1_5
 L  lead_y_lo_2_1_5
 L  lead_x_up_2_1_6
 L  lead_x_lo_2_1_6
 L  lead_y_up_2_1_6
 L  lead_y_lo_2_1_6
 L  lead_x_up_2_1_7
 L  lead_x_lo_2_1_7
 L  lead_y_up_2_1_7
 L  lead_y_lo_2_1_7
 L  lead_x_up_2_1_8
 L  lead_x_lo_2_1_8
 L  lead_y_up_2_1_8
 L  lead_y_lo_2_1_8
 L  lead_x_up_2_1_9
 L  lead_x_lo_2_1_9
 L  lead_y_up_2_1_9
 L  lead_y_lo_2_1_9
 L  lead_x_up_2_1_10
 L  lead_x_lo_2_1_10
 L  lead_y_up_2_1_10
 L  lead_y_lo_2_1_10
 L  lead_x_up_2_1_11
 L  lead_x_lo_2_1_11
 L  lead_y_up_2_1_11
 L  lead_y_lo_2_1_11
 L  lead_x_up_2_2_0
 L  lead_x_lo_2_2_0
 L  lead_y_up_2_2_0
 L  lead_y_lo_2_2_0
 L  lead_x_up_2_2_1
 L  lead_x_lo_2_2_1
 L  lead_y_up_2_2_1
 L  lead_y_lo_2_2_1
 L  lead_x_up_2_2_2
 L  lead_x_lo_2_2_2
 L  lead_y_up_2_2_2
 L  lead_y_lo_2_2_2
 L  lead_x_up_2_2_3
 L  lead_x_lo_2_2_3
 L  lead_y_up_2_2_3
 L  lead_y_lo_2_2_3
 L  lead_x_up_2_2_4
 L  lead_x_lo_2_2_4
 L  lead_y_up_2_2_4
 L  lead_y_lo_2_2_4
 L  lead_x_up_2_2_5
 L  lead_x_lo_2_2_5
 L  lead_y_up_2_2_5
 L  lead_y_lo_2_2_5
 L  lead_x_up_2_2_6
 L  lead_x_lo_2_2_6
 L  lead_y_up_2_2_6
 L  lead_y_lo_2_2_6
 L  lead_x_up_2_2_7
 L  lead_x_lo_2_2_7
 L  lead_y_up_2_2_7
 L  lead_y_lo_2_2_7
 L  lead_x_up_2_2_8
 L  lead_x_lo_2_2_8
 L  lead_y_up_2_2_8
 L  lead_y_lo_2_2_8
 L  lead_x_up_2_2_9
 L  lead_x_lo_2_2_9
 L  lead_y_up_2_2_9
 L  lead_y_lo_2_2_9
 L  lead_x_up_2_2_10
 L  lead_x_lo_2_2_10
 L  lead_y_up_2_2_10
 L  lead_y_lo_2_2_10
 L  lead_x_up_2_2_11
 L  lead_x_lo_2_2_11
 L  lead_y_up_2_2_11
 L  lead_y_lo_2_2_11
 E  psi_def_0_0
 E  psi_def_0_1
 E  psi_def_0_2
 E  psi_def_0_3
 L  disc2_0_0
 E  disc3_0_0
 L  disc_excl_0_0
 L  disc1_0_1
 L  disc2_0_1
 E  disc3_0_1
 L  disc_excl_0_1
 L  disc1_0_2
 L  disc2_0_2
 E  disc3_0_2
 L  disc_excl_0_2
 E  psi_def_1_0
 E  psi_def_1_1
 E  psi_def_1_2
 E  psi_def_1_3
 E  disc3_1_0
 L  disc_excl_1_0
 L  disc1_1_1
 L  disc2_1_1
 E  disc3_1_1
 L  disc_excl_1_1
 L  disc1_1_2
 L  disc2_1_2
 E  disc3_1_2
 L  disc_excl_1_2
 E  psi_def_2_0
 E  psi_def_2_1
 E  psi_def_2_2
 E  psi_def_2_3
 L  disc1_2_0
 E  disc3_2_0
 L  disc_excl_2_0
 L  disc1_2_1
 L  disc2_2_1
 E  disc3_2_1
 L  disc_excl_2_1
 L  disc1_2_2
 L  disc2_2_2
 E  disc3_2_2
 L  disc_excl_2_2
 E  indeg_1_0
 E  indeg_2_0
 E  outdeg_0_0
 E  outdeg_1_0
 E  indeg_1_1
 E  indeg_2_1
 E  outdeg_0_1
 E  outdeg_1_1
 E  indeg_1_2
 E  indeg_2_2
 E  outdeg_0_2
 E  outdeg_1_2
 E  indeg_1_3
 E  indeg_2_3
 E  outdeg_0_3
 E  outdeg_1_3
 L  cone_0_1_1_0_0
 L  cone_0_1_1_0_1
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
 L  cone_0_1_1_5_3
 L  cone_0_1_1_5_4
 L  cone_0_1_1_5_5
 L  cone_0_1_1_6_0
 L  cone_0_1_1_6_1
 L  cone_0_1_1_6_2
 L  cone_0_1_1_6_3
 L  cone_0_1_1_6_4
 L  cone_0_1_1_6_5
 L  cone_0_1_1_7_0
 L  cone_0_1_1_7_1
 L  cone_0_1_1_7_2
 L  cone_0_1_1_7_3
 L  cone_0_1_1_7_4
 L  cone_0_1_1_7_5
 L  cone_0_1_1_8_0
 L  cone_0_1_1_8_1
 L  cone_0_1_1_8_2
 L  cone_0_1_1_8_3
 L  cone_0_1_1_8_4
 L  cone_0_1_1_8_5
 L  cone_0_1_1_9_0
 L  cone_0_1_1_9_1
 L  cone_0_1_1_9_2
 L  cone_0_1_1_9_3
 L  cone_0_1_1_9_4
 L  cone_0_1_1_9_5
 L  cone_0_1_1_10_0
 L  cone_0_1_1_10_1
 L  cone_0_1_1_10_2
 L  cone_0_1_1_10_3
 L  cone_0_1_1_10_4
 L  cone_0_1_1_10_5
 L  cone_0_1_1_11_0
 L  cone_0_1_1_11_1
 L  cone_0_1_1_11_2
 L  cone_0_1_1_11_3
 L  cone_0_1_1_11_5
 L  cone_0_1_2_0_0
 L  cone_0_1_2_0_1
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
 L  cone_0_1_2_5_3
 L  cone_0_1_2_5_4
 L  cone_0_1_2_5_5
 L  cone_0_1_2_6_0
 L  cone_0_1_2_6_1
 L  cone_0_1_2_6_2
 L  cone_0_1_2_6_3
 L  cone_0_1_2_6_4
 L  cone_0_1_2_6_5
 L  cone_0_1_2_7_0
 L  cone_0_1_2_7_1
 L  cone_0_1_2_7_2
 L  cone_0_1_2_7_3
 L  cone_0_1_2_7_4
 L  cone_0_1_2_7_5
 L  cone_0_1_2_8_0
 L  cone_0_1_2_8_1
 L  cone_0_1_2_8_2
 L  cone_0_1_2_8_3
 L  cone_0_1_2_8_4
 L  cone_0_1_2_8_5
 L  cone_0_1_2_9_0
 L  cone_0_1_2_9_1
 L  cone_0_1_2_9_2
 L  cone_0_1_2_9_3
 L  cone_0_1_2_9_4
 L  cone_0_1_2_9_5
 L  cone_0_1_2_10_0
 L  cone_0_1_2_10_1
 L  cone_0_1_2_10_2
 L  cone_0_1_2_10_3
 L  cone_0_1_2_10_4
 L  cone_0_1_2_10_5
 L  cone_0_1_2_11_0
 L  cone_0_1_2_11_1
 L  cone_0_1_2_11_2
 L  cone_0_1_2_11_3
 L  cone_0_1_2_11_5
 L  cone_0_1_3_0_0
 L  cone_0_1_3_0_1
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
 L  cone_0_1_3_5_3
 L  cone_0_1_3_5_4
 L  cone_0_1_3_5_5
 L  cone_0_1_3_6_0
 L  cone_0_1_3_6_1
 L  cone_0_1_3_6_2
 L  cone_0_1_3_6_3
 L  cone_0_1_3_6_4
 L  cone_0_1_3_6_5
 L  cone_0_1_3_7_0
 L  cone_0_1_3_7_1
 L  cone_0_1_3_7_2
 L  cone_0_1_3_7_3
 L  cone_0_1_3_7_4
 L  cone_0_1_3_7_5
 L  cone_0_1_3_8_0
 L  cone_0_1_3_8_1
 L  cone_0_1_3_8_2
 L  cone_0_1_3_8_3
 L  cone_0_1_3_8_4
 L  cone_0_1_3_8_5
 L  cone_0_1_3_9_0
 L  cone_0_1_3_9_1
 L  cone_0_1_3_9_2
 L  cone_0_1_3_9_3
 L  cone_0_1_3_9_4
 L  cone_0_1_3_9_5
 L  cone_0_1_3_10_0
 L  cone_0_1_3_10_1
 L  cone_0_1_3_10_2
 L  cone_0_1_3_10_3
 L  cone_0_1_3_10_4
 L  cone_0_1_3_10_5
 L  cone_0_1_3_11_0
 L  cone_0_1_3_11_1
 L  cone_0_1_3_11_2
 L  cone_0_1_3_11_3
 L  cone_0_1_3_11_5
 L  cone_0_2_0_8_0
 L  cone_0_2_1_0_0
 L  cone_0_2_1_0_1
 L  cone_0_2_1_0_5
 L  cone_0_2_1_1_0
 L  cone_0_2_1_1_5
 L  cone_0_2_1_2_0
 L  cone_0_2_1_2_5
 L  cone_0_2_1_3_0
 L  cone_0_2_1_3_5
 L  cone_0_2_1_4_0
 L  cone_0_2_1_4_5
 L  cone_0_2_1_5_0
 L  cone_0_2_1_5_3
 L  cone_0_2_1_5_4
 L  cone_0_2_1_5_5
 L  cone_0_2_1_6_0
 L  cone_0_2_1_6_1
 L  cone_0_2_1_6_2
 L  cone_0_2_1_6_3
 L  cone_0_2_1_6_4
 L  cone_0_2_1_6_5
 L  cone_0_2_1_7_0
 L  cone_0_2_1_7_1
 L  cone_0_2_1_7_2
 L  cone_0_2_1_7_3
 L  cone_0_2_1_7_4
 L  cone_0_2_1_7_5
 L  cone_0_2_1_8_0
 L  cone_0_2_1_8_1
 L  cone_0_2_1_8_2
 L  cone_0_2_1_8_3
 L  cone_0_2_1_8_4
 L  cone_0_2_1_8_5
 L  cone_0_2_1_9_0
 L  cone_0_2_1_9_1
 L  cone_0_2_1_9_2
 L  cone_0_2_1_9_3
 L  cone_0_2_1_9_4
 L  cone_0_2_1_9_5
 L  cone_0_2_1_10_0
 L  cone_0_2_1_10_1
 L  cone_0_2_1_10_2
 L  cone_0_2_1_10_3
 L  cone_0_2_1_10_4
 L  cone_0_2_1_10_5
 L  cone_0_2_1_11_0
 L  cone_0_2_1_11_1
 L  cone_0_2_1_11_2
 L  cone_0_2_1_11_3
 L  cone_0_2_1_11_5
 L  cone_0_2_2_0_0
 L  cone_0_2_2_0_1
 L  cone_0_2_2_0_5
 L  cone_0_2_2_1_0
 L  cone_0_2_2_1_5
 L  cone_0_2_2_2_0
 L  cone_0_2_2_2_5
 L  cone_0_2_2_3_0
 L  cone_0_2_2_3_5
 L  cone_0_2_2_4_0
 L  cone_0_2_2_4_5
 L  cone_0_2_2_5_0
 L  cone_0_2_2_5_3
 L  cone_0_2_2_5_4
 L  cone_0_2_2_5_5
 L  cone_0_2_2_6_0
 L  cone_0_2_2_6_1
 L  cone_0_2_2_6_2
 L  cone_0_2_2_6_3
 L  cone_0_2_2_6_4
 L  cone_0_2_2_6_5
 L  cone_0_2_2_7_0
 L  cone_0_2_2_7_1
 L  cone_0_2_2_7_2
 L  cone_0_2_2_7_3
 L  cone_0_2_2_7_4
 L  cone_0_2_2_7_5
 L  cone_0_2_2_8_0
 L  cone_0_2_2_8_1
 L  cone_0_2_2_8_2
 L  cone_0_2_2_8_3
 L  cone_0_2_2_8_4
 L  cone_0_2_2_8_5
 L  cone_0_2_2_9_0
 L  cone_0_2_2_9_1
 L  cone_0_2_2_9_2
 L  cone_0_2_2_9_3
 L  cone_0_2_2_9_4
 L  cone_0_2_2_9_5
 L  cone_0_2_2_10_0
 L  cone_0_2_2_10_1
 L  cone_0_2_2_10_2
 L  cone_0_2_2_10_3
 L  cone_0_2_2_10_4
 L  cone_0_2_2_10_5
 L  cone_0_2_2_11_0
 L  cone_0_2_2_11_1
 L  cone_0_2_2_11_2
 L  cone_0_2_2_11_3
 L  cone_0_2_2_11_5
 L  cone_0_2_3_0_0
 L  cone_0_2_3_0_1
 L  cone_0_2_3_0_5
 L  cone_0_2_3_1_0
 L  cone_0_2_3_1_5
 L  cone_0_2_3_2_0
 L  cone_0_2_3_2_5
 L  cone_0_2_3_3_0
 L  cone_0_2_3_3_5
 L  cone_0_2_3_4_0
 L  cone_0_2_3_4_5
 L  cone_0_2_3_5_0
 L  cone_0_2_3_5_3
 L  cone_0_2_3_5_4
 L  cone_0_2_3_5_5
 L  cone_0_2_3_6_0
 L  cone_0_2_3_6_1
 L  cone_0_2_3_6_2
 L  cone_0_2_3_6_3
 L  cone_0_2_3_6_4
 L  cone_0_2_3_6_5
 L  cone_0_2_3_7_0
 L  cone_0_2_3_7_1
 L  cone_0_2_3_7_2
 L  cone_0_2_3_7_3
 L  cone_0_2_3_7_4
 L  cone_0_2_3_7_5
 L  cone_0_2_3_8_0
 L  cone_0_2_3_8_1
 L  cone_0_2_3_8_2
 L  cone_0_2_3_8_3
 L  cone_0_2_3_8_4
 L  cone_0_2_3_8_5
 L  cone_0_2_3_9_0
 L  cone_0_2_3_9_1
 L  cone_0_2_3_9_2
 L  cone_0_2_3_9_3
 L  cone_0_2_3_9_4
 L  cone_0_2_3_9_5
 L  cone_0_2_3_10_0
 L  cone_0_2_3_10_1
 L  cone_0_2_3_10_2
 L  cone_0_2_3_10_3
 L  cone_0_2_3_10_4
 L  cone_0_2_3_10_5
 L  cone_0_2_3_11_0
 L  cone_0_2_3_11_1
 L  cone_0_2_3_11_2
 L  cone_0_2_3_11_3
 L  cone_0_2_3_11_5
 L  cone_1_2_1_0_0
 L  cone_1_2_1_0_1
 L  cone_1_2_1_0_2
 L  cone_1_2_1_0_3
 L  cone_1_2_1_0_4
 L  cone_1_2_1_0_5
 L  cone_1_2_1_1_0
 L  cone_1_2_1_1_1
 L  cone_1_2_1_1_2
 L  cone_1_2_1_1_3
 L  cone_1_2_1_1_4
 L  cone_1_2_1_1_5
 L  cone_1_2_1_2_0
 L  cone_1_2_1_2_1
 L  cone_1_2_1_2_2
 L  cone_1_2_1_2_3
 L  cone_1_2_1_2_4
 L  cone_1_2_1_2_5
 L  cone_1_2_1_3_0
 L  cone_1_2_1_3_1
 L  cone_1_2_1_3_2
 L  cone_1_2_1_3_3
 L  cone_1_2_1_3_4
 L  cone_1_2_1_3_5
 L  cone_1_2_1_4_0
 L  cone_1_2_1_4_1
 L  cone_1_2_1_4_2
 L  cone_1_2_1_4_3
 L  cone_1_2_1_4_4
 L  cone_1_2_1_4_5
 L  cone_1_2_1_5_0
 L  cone_1_2_1_5_1
 L  cone_1_2_1_5_2
 L  cone_1_2_1_5_3
 L  cone_1_2_1_5_4
 L  cone_1_2_1_5_5
 L  cone_1_2_1_6_0
 L  cone_1_2_1_6_1
 L  cone_1_2_1_6_2
 L  cone_1_2_1_6_3
 L  cone_1_2_1_6_4
 L  cone_1_2_1_6_5
 L  cone_1_2_1_7_0
 L  cone_1_2_1_7_1
 L  cone_1_2_1_7_2
 L  cone_1_2_1_7_3
 L  cone_1_2_1_7_4
 L  cone_1_2_1_7_5
 L  cone_1_2_1_8_0
 L  cone_1_2_1_8_1
 L  cone_1_2_1_8_2
 L  cone_1_2_1_8_3
 L  cone_1_2_1_8_4
 L  cone_1_2_1_8_5
 L  cone_1_2_1_9_0
 L  cone_1_2_1_9_1
 L  cone_1_2_1_9_2
 L  cone_1_2_1_9_3
 L  cone_1_2_1_9_4
 L  cone_1_2_1_9_5
 L  cone_1_2_1_10_0
 L  cone_1_2_1_10_1
 L  cone_1_2_1_10_2
 L  cone_1_2_1_10_3
 L  cone_1_2_1_10_4
 L  cone_1_2_1_10_5
 L  cone_1_2_1_11_0
 L  cone_1_2_1_11_1
 L  cone_1_2_1_11_2
 L  cone_1_2_1_11_3
 L  cone_1_2_1_11_4
 L  cone_1_2_1_11_5
 L  cone_1_2_2_0_0
 L  cone_1_2_2_0_1
 L  cone_1_2_2_0_2
 L  cone_1_2_2_0_3
 L  cone_1_2_2_0_4
 L  cone_1_2_2_0_5
 L  cone_1_2_2_1_0
 L  cone_1_2_2_1_1
 L  cone_1_2_2_1_2
 L  cone_1_2_2_1_3
 L  cone_1_2_2_1_4
 L  cone_1_2_2_1_5
 L  cone_1_2_2_2_0
 L  cone_1_2_2_2_1
 L  cone_1_2_2_2_2
 L  cone_1_2_2_2_3
 L  cone_1_2_2_2_4
 L  cone_1_2_2_2_5
 L  cone_1_2_2_3_0
 L  cone_1_2_2_3_1
 L  cone_1_2_2_3_2
 L  cone_1_2_2_3_3
 L  cone_1_2_2_3_4
 L  cone_1_2_2_3_5
 L  cone_1_2_2_4_0
 L  cone_1_2_2_4_1
 L  cone_1_2_2_4_2
 L  cone_1_2_2_4_3
 L  cone_1_2_2_4_4
 L  cone_1_2_2_4_5
 L  cone_1_2_2_5_0
 L  cone_1_2_2_5_1
 L  cone_1_2_2_5_2
 L  cone_1_2_2_5_3
 L  cone_1_2_2_5_4
 L  cone_1_2_2_5_5
 L  cone_1_2_2_6_0
 L  cone_1_2_2_6_1
 L  cone_1_2_2_6_2
 L  cone_1_2_2_6_3
 L  cone_1_2_2_6_4
 L  cone_1_2_2_6_5
 L  cone_1_2_2_7_0
 L  cone_1_2_2_7_1
 L  cone_1_2_2_7_2
 L  cone_1_2_2_7_3
 L  cone_1_2_2_7_4
 L  cone_1_2_2_7_5
 L  cone_1_2_2_8_0
 L  cone_1_2_2_8_1
 L  cone_1_2_2_8_2
 L  cone_1_2_2_8_3
 L  cone_1_2_2_8_4
 L  cone_1_2_2_8_5
 L  cone_1_2_2_9_0
 L  cone_1_2_2_9_1
 L  cone_1_2_2_9_2
 L  cone_1_2_2_9_3
 L  cone_1_2_2_9_4
 L  cone_1_2_2_9_5
 L  cone_1_2_2_10_0
 L  cone_1_2_2_10_1
 L  cone_1_2_2_10_2
 L  cone_1_2_2_10_3
 L  cone_1_2_2_10_4
 L  cone_1_2_2_10_5
 L  cone_1_2_2_11_0
 L  cone_1_2_2_11_1
 L  cone_1_2_2_11_2
 L  cone_1_2_2_11_3
 L  cone_1_2_2_11_4
 L  cone_1_2_2_11_5
 L  cone_1_2_3_0_0
 L  cone_1_2_3_0_1
 L  cone_1_2_3_0_2
 L  cone_1_2_3_0_3
 L  cone_1_2_3_0_4
 L  cone_1_2_3_0_5
 L  cone_1_2_3_1_0
 L  cone_1_2_3_1_1
 L  cone_1_2_3_1_2
 L  cone_1_2_3_1_3
 L  cone_1_2_3_1_4
 L  cone_1_2_3_1_5
 L  cone_1_2_3_2_0
 L  cone_1_2_3_2_1
 L  cone_1_2_3_2_2
 L  cone_1_2_3_2_3
 L  cone_1_2_3_2_4
 L  cone_1_2_3_2_5
 L  cone_1_2_3_3_0
 L  cone_1_2_3_3_1
 L  cone_1_2_3_3_2
 L  cone_1_2_3_3_3
 L  cone_1_2_3_3_4
 L  cone_1_2_3_3_5
 L  cone_1_2_3_4_0
 L  cone_1_2_3_4_1
 L  cone_1_2_3_4_2
 L  cone_1_2_3_4_3
 L  cone_1_2_3_4_4
 L  cone_1_2_3_4_5
 L  cone_1_2_3_5_0
 L  cone_1_2_3_5_1
 L  cone_1_2_3_5_2
 L  cone_1_2_3_5_3
 L  cone_1_2_3_5_4
 L  cone_1_2_3_5_5
 L  cone_1_2_3_6_0
 L  cone_1_2_3_6_1
 L  cone_1_2_3_6_2
 L  cone_1_2_3_6_3
 L  cone_1_2_3_6_4
 L  cone_1_2_3_6_5
 L  cone_1_2_3_7_0
 L  cone_1_2_3_7_1
 L  cone_1_2_3_7_2
 L  cone_1_2_3_7_3
 L  cone_1_2_3_7_4
 L  cone_1_2_3_7_5
 L  cone_1_2_3_8_0
 L  cone_1_2_3_8_1
 L  cone_1_2_3_8_2
 L  cone_1_2_3_8_3
 L  cone_1_2_3_8_4
 L  cone_1_2_3_8_5
 L  cone_1_2_3_9_0
 L  cone_1_2_3_9_1
 L  cone_1_2_3_9_2
 L  cone_1_2_3_9_3
 L  cone_1_2_3_9_4
 L  cone_1_2_3_9_5
 L  cone_1_2_3_10_0
 L  cone_1_2_3_10_1
 L  cone_1_2_3_10_2
 L  cone_1_2_3_10_3
 L  cone_1_2_3_10_4
 L  cone_1_2_3_10_5
 L  cone_1_2_3_11_0
 L  cone_1_2_3_11_1
 L  cone_1_2_3_11_2
 L  cone_1_2_3_11_3
 L  cone_1_2_3_11_4
 L  cone_1_2_3_11_5
 L  cone_dt_1_2_0_6_5
 L  cone_dt_1_2_1_0_0
 L  cone_dt_1_2_1_0_1
 L  cone_dt_1_2_1_0_2
 L  cone_dt_1_2_1_0_3
 L  cone_dt_1_2_1_0_4
 L  cone_dt_1_2_1_0_5
 L  cone_dt_1_2_1_1_0
 L  cone_dt_1_2_1_1_1
 L  cone_dt_1_2_1_1_2
 L  cone_dt_1_2_1_1_3
 L  cone_dt_1_2_1_1_4
 L  cone_dt_1_2_1_1_5
 L  cone_dt_1_2_1_2_0
 L  cone_dt_1_2_1_2_1
 L  cone_dt_1_2_1_2_2
 L  cone_dt_1_2_1_2_3
 L  cone_dt_1_2_1_2_4
 L  cone_dt_1_2_1_2_5
 L  cone_dt_1_2_1_3_0
 L  cone_dt_1_2_1_3_1
 L  cone_dt_1_2_1_3_2
 L  cone_dt_1_2_1_3_3
 L  cone_dt_1_2_1_3_4
 L  cone_dt_1_2_1_3_5
 L  cone_dt_1_2_1_4_0
 L  cone_dt_1_2_1_4_1
 L  cone_dt_1_2_1_4_2
 L  cone_dt_1_2_1_4_3
 L  cone_dt_1_2_1_4_4
 L  cone_dt_1_2_1_4_5
 L  cone_dt_1_2_1_5_0
 L  cone_dt_1_2_1_5_1
 L  cone_dt_1_2_1_5_2
 L  cone_dt_1_2_1_5_3
 L  cone_dt_1_2_1_5_4
 L  cone_dt_1_2_1_5_5
 L  cone_dt_1_2_1_6_0
 L  cone_dt_1_2_1_6_1
 L  cone_dt_1_2_1_6_2
 L  cone_dt_1_2_1_6_3
 L  cone_dt_1_2_1_6_4
 L  cone_dt_1_2_1_6_5
 L  cone_dt_1_2_1_7_0
 L  cone_dt_1_2_1_7_1
 L  cone_dt_1_2_1_7_2
 L  cone_dt_1_2_1_7_3
 L  cone_dt_1_2_1_7_4
 L  cone_dt_1_2_1_7_5
 L  cone_dt_1_2_1_8_0
 L  cone_dt_1_2_1_8_1
 L  cone_dt_1_2_1_8_2
 L  cone_dt_1_2_1_8_3
 L  cone_dt_1_2_1_8_4
 L  cone_dt_1_2_1_8_5
 L  cone_dt_1_2_1_9_0
 L  cone_dt_1_2_1_9_1
 L  cone_dt_1_2_1_9_2
 L  cone_dt_1_2_1_9_3
 L  cone_dt_1_2_1_9_4
 L  cone_dt_1_2_1_9_5
 L  cone_dt_1_2_1_10_0
 L  cone_dt_1_2_1_10_1
 L  cone_dt_1_2_1_10_2
 L  cone_dt_1_2_1_10_3
 L  cone_dt_1_2_1_10_4
 L  cone_dt_1_2_1_10_5
 L  cone_dt_1_2_1_11_0
 L  cone_dt_1_2_1_11_1
 L  cone_dt_1_2_1_11_2
 L  cone_dt_1_2_1_11_3
 L  cone_dt_1_2_1_11_4
 L  cone_dt_1_2_1_11_5
 L  cone_dt_1_2_2_0_0
 L  cone_dt_1_2_2_0_1
 L  cone_dt_1_2_2_0_2
 L  cone_dt_1_2_2_0_3
 L  cone_dt_1_2_2_0_4
 L  cone_dt_1_2_2_0_5
 L  cone_dt_1_2_2_1_0
 L  cone_dt_1_2_2_1_1
 L  cone_dt_1_2_2_1_2
 L  cone_dt_1_2_2_1_3
 L  cone_dt_1_2_2_1_4
 L  cone_dt_1_2_2_1_5
 L  cone_dt_1_2_2_2_0
 L  cone_dt_1_2_2_2_1
 L  cone_dt_1_2_2_2_2
 L  cone_dt_1_2_2_2_3
 L  cone_dt_1_2_2_2_4
 L  cone_dt_1_2_2_2_5
 L  cone_dt_1_2_2_3_0
 L  cone_dt_1_2_2_3_1
 L  cone_dt_1_2_2_3_2
 L  cone_dt_1_2_2_3_3
 L  cone_dt_1_2_2_3_4
 L  cone_dt_1_2_2_3_5
 L  cone_dt_1_2_2_4_0
 L  cone_dt_1_2_2_4_1
 L  cone_dt_1_2_2_4_2
 L  cone_dt_1_2_2_4_3
 L  cone_dt_1_2_2_4_4
 L  cone_dt_1_2_2_4_5
 L  cone_dt_1_2_2_5_0
 L  cone_dt_1_2_2_5_1
 L  cone_dt_1_2_2_5_2
 L  cone_dt_1_2_2_5_3
 L  cone_dt_1_2_2_5_4
 L  cone_dt_1_2_2_5_5
 L  cone_dt_1_2_2_6_0
 L  cone_dt_1_2_2_6_1
 L  cone_dt_1_2_2_6_2
 L  cone_dt_1_2_2_6_3
 L  cone_dt_1_2_2_6_4
 L  cone_dt_1_2_2_6_5
 L  cone_dt_1_2_2_7_0
 L  cone_dt_1_2_2_7_1
 L  cone_dt_1_2_2_7_2
 L  cone_dt_1_2_2_7_3
 L  cone_dt_1_2_2_7_4
 L  cone_dt_1_2_2_7_5
 L  cone_dt_1_2_2_8_0
 L  cone_dt_1_2_2_8_1
 L  cone_dt_1_2_2_8_2
 L  cone_dt_1_2_2_8_3
 L  cone_dt_1_2_2_8_4
 L  cone_dt_1_2_2_8_5
 L  cone_dt_1_2_2_9_0
 L  cone_dt_1_2_2_9_1
 L  cone_dt_1_2_2_9_2
 L  cone_dt_1_2_2_9_3
 L  cone_dt_1_2_2_9_4
 L  cone_dt_1_2_2_9_5
 L  cone_dt_1_2_2_10_0
 L  cone_dt_1_2_2_10_1
 L  cone_dt_1_2_2_10_2
 L  cone_dt_1_2_2_10_3
 L  cone_dt_1_2_2_10_4
 L  cone_dt_1_2_2_10_5
 L  cone_dt_1_2_2_11_0
 L  cone_dt_1_2_2_11_1
 L  cone_dt_1_2_2_11_2
 L  cone_dt_1_2_2_11_3
 L  cone_dt_1_2_2_11_4
 L  cone_dt_1_2_2_11_5
 G  los_pick_0_1_0_0_0
 L  los_0_1_0_1_6_1
 L  los_dt_0_1_0_1_6_1
 L  los_0_1_0_1_7_1
 L  los_dt_0_1_0_1_7_1
 L  los_0_1_0_1_8_1
 L  los_dt_0_1_0_1_8_1
 G  los_pick_0_1_0_1_0
 L  los_0_1_0_2_6_1
 L  los_dt_0_1_0_2_6_1
 L  los_0_1_0_2_7_1
 L  los_dt_0_1_0_2_7_1
 L  los_0_1_0_2_8_1
 L  los_dt_0_1_0_2_8_1
 G  los_pick_0_1_0_2_0
 L  los_0_1_0_3_6_1
 L  los_0_1_0_3_7_1
 L  los_0_1_0_3_8_1
 G  los_pick_0_1_0_3_0
 G  los_pick_0_2_0_0_0
 L  los_0_2_0_1_6_1
 L  los_dt_0_2_0_1_6_1
 L  los_0_2_0_1_7_1
 L  los_dt_0_2_0_1_7_1
 L  los_0_2_0_1_8_1
 L  los_dt_0_2_0_1_8_1
 G  los_pick_0_2_0_1_0
 L  los_0_2_0_2_6_1
 L  los_dt_0_2_0_2_6_1
 L  los_0_2_0_2_7_1
 L  los_dt_0_2_0_2_7_1
 L  los_0_2_0_2_8_1
 L  los_dt_0_2_0_2_8_1
 G  los_pick_0_2_0_2_0
 L  los_0_2_0_3_6_1
 L  los_0_2_0_3_7_1
 L  los_0_2_0_3_8_1
 G  los_pick_0_2_0_3_0
 G  los_pick_1_2_0_0_0
 L  los_1_2_0_1_0_0
 L  los_1_2_0_1_0_1
 L  los_dt_1_2_0_1_0_0
 L  los_dt_1_2_0_1_0_1
 L  los_1_2_0_1_1_0
 L  los_1_2_0_1_1_1
 L  los_dt_1_2_0_1_1_0
 L  los_dt_1_2_0_1_1_1
 L  los_1_2_0_1_2_0
 L  los_1_2_0_1_2_1
 L  los_dt_1_2_0_1_2_0
 L  los_dt_1_2_0_1_2_1
 L  los_1_2_0_1_4_0
 L  los_1_2_0_1_4_1
 L  los_dt_1_2_0_1_4_0
 L  los_dt_1_2_0_1_4_1
 L  los_1_2_0_1_5_0
 L  los_1_2_0_1_5_1
 L  los_dt_1_2_0_1_5_0
 L  los_dt_1_2_0_1_5_1
 L  los_1_2_0_1_6_0
 L  los_1_2_0_1_6_1
 L  los_dt_1_2_0_1_6_0
 L  los_dt_1_2_0_1_6_1
 L  los_1_2_0_1_7_0
 L  los_1_2_0_1_7_1
 L  los_dt_1_2_0_1_7_0
 L  los_dt_1_2_0_1_7_1
 L  los_1_2_0_1_8_0
 L  los_1_2_0_1_8_1
 L  los_dt_1_2_0_1_8_0
 L  los_dt_1_2_0_1_8_1
 L  los_1_2_0_1_9_0
 L  los_1_2_0_1_9_1
 L  los_dt_1_2_0_1_9_0
 L  los_dt_1_2_0_1_9_1
 L  los_1_2_0_1_10_0
 L  los_1_2_0_1_10_1
 L  los_dt_1_2_0_1_10_0
 L  los_dt_1_2_0_1_10_1
 L  los_1_2_0_1_11_0
 L  los_1_2_0_1_11_1
 L  los_dt_1_2_0_1_11_0
 L  los_dt_1_2_0_1_11_1
 G  los_pick_1_2_0_1_0
 L  los_1_2_0_2_0_0
 L  los_1_2_0_2_0_1
 L  los_dt_1_2_0_2_0_0
 L  los_dt_1_2_0_2_0_1
 L  los_1_2_0_2_1_0
 L  los_1_2_0_2_1_1
 L  los_dt_1_2_0_2_1_0
 L  los_dt_1_2_0_2_1_1
 L  los_1_2_0_2_2_0
 L  los_1_2_0_2_2_1
 L  los_dt_1_2_0_2_2_0
 L  los_dt_1_2_0_2_2_1
 L  los_1_2_0_2_4_0
 L  los_1_2_0_2_4_1
 L  los_dt_1_2_0_2_4_0
 L  los_dt_1_2_0_2_4_1
 L  los_1_2_0_2_5_0
 L  los_1_2_0_2_5_1
 L  los_dt_1_2_0_2_5_0
 L  los_dt_1_2_0_2_5_1
 L  los_1_2_0_2_6_0
 L  los_1_2_0_2_6_1
 L  los_dt_1_2_0_2_6_0
 L  los_dt_1_2_0_2_6_1
 L  los_1_2_0_2_7_0
 L  los_1_2_0_2_7_1
 L  los_dt_1_2_0_2_7_0
 L  los_dt_1_2_0_2_7_1
 L  los_1_2_0_2_8_0
 L  los_1_2_0_2_8_1
 L  los_dt_1_2_0_2_8_0
 L  los_dt_1_2_0_2_8_1
 L  los_1_2_0_2_9_0
 L  los_1_2_0_2_9_1
 L  los_dt_1_2_0_2_9_0
 L  los_dt_1_2_0_2_9_1
 L  los_1_2_0_2_10_0
 L  los_1_2_0_2_10_1
 L  los_dt_1_2_0_2_10_0
 L  los_dt_1_2_0_2_10_1
 L  los_1_2_0_2_11_0
 L  los_1_2_0_2_11_1
 L  los_dt_1_2_0_2_11_0
 L  los_dt_1_2_0_2_11_1
 G  los_pick_1_2_0_2_0
 L  los_1_2_0_3_0_0
 L  los_1_2_0_3_0_1
 L  los_1_2_0_3_1_0
 L  los_1_2_0_3_1_1
 L  los_1_2_0_3_2_0
 L  los_1_2_0_3_2_1
 L  los_1_2_0_3_4_0
 L  los_1_2_0_3_4_1
 L  los_1_2_0_3_5_0
 L  los_1_2_0_3_5_1
 L  los_1_2_0_3_6_0
 L  los_1_2_0_3_6_1
 L  los_1_2_0_3_7_0
 L  los_1_2_0_3_7_1
 L  los_1_2_0_3_8_0
 L  los_1_2_0_3_8_1
 L  los_1_2_0_3_9_0
 L  los_1_2_0_3_9_1
 L  los_1_2_0_3_10_0
 L  los_1_2_0_3_10_1
 L  los_1_2_0_3_11_0
 L  los_1_2_0_3_11_1
 G  los_pick_1_2_0_3_0
 G  los_pick_0_1_1_0_0
 L  los_0_1_1_1_0_1
 L  los_dt_0_1_1_1_0_1
 L  los_0_1_1_1_1_1
 L  los_dt_0_1_1_1_1_1
 L  los_0_1_1_1_2_1
 L  los_dt_0_1_1_1_2_1
 L  los_0_1_1_1_3_1
 L  los_dt_0_1_1_1_3_1
 L  los_0_1_1_1_4_1
 L  los_dt_0_1_1_1_4_1
 L  los_0_1_1_1_11_1
 L  los_dt_0_1_1_1_11_1
 G  los_pick_0_1_1_1_0
 L  los_0_1_1_2_0_1
 L  los_dt_0_1_1_2_0_1
 L  los_0_1_1_2_1_1
 L  los_dt_0_1_1_2_1_1
 L  los_0_1_1_2_2_1
 L  los_dt_0_1_1_2_2_1
 L  los_0_1_1_2_3_1
 L  los_dt_0_1_1_2_3_1
 L  los_0_1_1_2_4_1
 L  los_dt_0_1_1_2_4_1
 L  los_0_1_1_2_11_1
 L  los_dt_0_1_1_2_11_1
 G  los_pick_0_1_1_2_0
 L  los_0_1_1_3_0_1
 L  los_0_1_1_3_1_1
 L  los_0_1_1_3_2_1
 L  los_0_1_1_3_3_1
 L  los_0_1_1_3_4_1
 L  los_0_1_1_3_11_1
 G  los_pick_0_1_1_3_0
 G  los_pick_0_2_1_0_0
 L  los_0_2_1_1_0_1
 L  los_dt_0_2_1_1_0_1
 L  los_0_2_1_1_1_1
 L  los_dt_0_2_1_1_1_1
 L  los_0_2_1_1_2_1
 L  los_dt_0_2_1_1_2_1
 L  los_0_2_1_1_3_1
 L  los_dt_0_2_1_1_3_1
 L  los_0_2_1_1_4_1
 L  los_dt_0_2_1_1_4_1
 L  los_0_2_1_1_11_1
 L  los_dt_0_2_1_1_11_1
 G  los_pick_0_2_1_1_0
 L  los_0_2_1_2_0_1
 L  los_dt_0_2_1_2_0_1
 L  los_0_2_1_2_1_1
 L  los_dt_0_2_1_2_1_1
 L  los_0_2_1_2_2_1
 L  los_dt_0_2_1_2_2_1
 L  los_0_2_1_2_3_1
 L  los_dt_0_2_1_2_3_1
 L  los_0_2_1_2_4_1
 L  los_dt_0_2_1_2_4_1
 L  los_0_2_1_2_11_1
 L  los_dt_0_2_1_2_11_1
 G  los_pick_0_2_1_2_0
 L  los_0_2_1_3_0_1
 L  los_0_2_1_3_1_1
 L  los_0_2_1_3_2_1
 L  los_0_2_1_3_3_1
 L  los_0_2_1_3_4_1
 L  los_0_2_1_3_11_1
 G  los_pick_0_2_1_3_0
 G  los_pick_1_2_1_0_0
 L  los_1_2_1_1_0_0
 L  los_1_2_1_1_0_1
 L  los_dt_1_2_1_1_0_0
 L  los_dt_1_2_1_1_0_1
 L  los_1_2_1_1_1_0
 L  los_1_2_1_1_1_1
 L  los_dt_1_2_1_1_1_0
 L  los_dt_1_2_1_1_1_1
 L  los_1_2_1_1_2_0
 L  los_1_2_1_1_2_1
 L  los_dt_1_2_1_1_2_0
 L  los_dt_1_2_1_1_2_1
 L  los_1_2_1_1_3_0
 L  los_1_2_1_1_3_1
 L  los_dt_1_2_1_1_3_0
 L  los_dt_1_2_1_1_3_1
 L  los_1_2_1_1_4_0
 L  los_1_2_1_1_4_1
 L  los_dt_1_2_1_1_4_0
 L  los_dt_1_2_1_1_4_1
 L  los_1_2_1_1_5_0
 L  los_1_2_1_1_5_1
 L  los_dt_1_2_1_1_5_0
 L  los_dt_1_2_1_1_5_1
 L  los_1_2_1_1_6_0
 L  los_1_2_1_1_6_1
 L  los_dt_1_2_1_1_6_0
 L  los_dt_1_2_1_1_6_1
 L  los_1_2_1_1_7_0
 L  los_1_2_1_1_7_1
 L  los_dt_1_2_1_1_7_0
 L  los_dt_1_2_1_1_7_1
 L  los_1_2_1_1_8_0
 L  los_1_2_1_1_8_1
 L  los_dt_1_2_1_1_8_0
 L  los_dt_1_2_1_1_8_1
 L  los_1_2_1_1_9_0
 L  los_1_2_1_1_9_1
 L  los_dt_1_2_1_1_9_0
 L  los_dt_1_2_1_1_9_1
 L  los_1_2_1_1_10_0
 L  los_1_2_1_1_10_1
 L  los_dt_1_2_1_1_10_0
 L  los_dt_1_2_1_1_10_1
 L  los_1_2_1_1_11_0
 L  los_1_2_1_1_11_1
 L  los_dt_1_2_1_1_11_0
 L  los_dt_1_2_1_1_11_1
 G  los_pick_1_2_1_1_0
 L  los_1_2_1_2_0_0
 L  los_1_2_1_2_0_1
 L  los_dt_1_2_1_2_0_0
 L  los_dt_1_2_1_2_0_1
 L  los_1_2_1_2_1_0
 L  los_1_2_1_2_1_1
 L  los_dt_1_2_1_2_1_0
 L  los_dt_1_2_1_2_1_1
 L  los_1_2_1_2_2_0
 L  los_1_2_1_2_2_1
 L  los_dt_1_2_1_2_2_0
 L  los_dt_1_2_1_2_2_1
 L  los_1_2_1_2_3_0
 L  los_1_2_1_2_3_1
 L  los_dt_1_2_1_2_3_0
 L  los_dt_1_2_1_2_3_1
 L  los_1_2_1_2_4_0
 L  los_1_2_1_2_4_1
 L  los_dt_1_2_1_2_4_0
 L  los_dt_1_2_1_2_4_1
 L  los_1_2_1_2_5_0
 L  los_1_2_1_2_5_1
 L  los_dt_1_2_1_2_5_0
 L  los_dt_1_2_1_2_5_1
 L  los_1_2_1_2_6_0
 L  los_1_2_1_2_6_1
 L  los_dt_1_2_1_2_6_0
 L  los_dt_1_2_1_2_6_1
 L  los_1_2_1_2_7_0
 L  los_1_2_1_2_7_1
 L  los_dt_1_2_1_2_7_0
 L  los_dt_1_2_1_2_7_1
 L  los_1_2_1_2_8_0
 L  los_1_2_1_2_8_1
 L  los_dt_1_2_1_2_8_0
 L  los_dt_1_2_1_2_8_1
 L  los_1_2_1_2_9_0
 L  los_1_2_1_2_9_1
 L  los_dt_1_2_1_2_9_0
 L  los_dt_1_2_1_2_9_1
 L  los_1_2_1_2_10_0
 L  los_1_2_1_2_10_1
 L  los_dt_1_2_1_2_10_0
 L  los_dt_1_2_1_2_10_1
 L  los_1_2_1_2_11_0
 L  los_1_2_1_2_11_1
 L  los_dt_1_2_1_2_11_0
 L  los_dt_1_2_1_2_11_1
 G  los_pick_1_2_1_2_0
 L  los_1_2_1_3_0_0
 L  los_1_2_1_3_0_1
 L  los_1_2_1_3_1_0
 L  los_1_2_1_3_1_1
 L  los_1_2_1_3_2_0
 L  los_1_2_1_3_2_1
 L  los_1_2_1_3_3_0
 L  los_1_2_1_3_3_1
 L  los_1_2_1_3_4_0
 L  los_1_2_1_3_4_1
 L  los_1_2_1_3_5_0
 L  los_1_2_1_3_5_1
 L  los_1_2_1_3_6_0
 L  los_1_2_1_3_6_1
 L  los_1_2_1_3_7_0
 L  los_1_2_1_3_7_1
 L  los_1_2_1_3_8_0
 L  los_1_2_1_3_8_1
 L  los_1_2_1_3_9_0
 L  los_1_2_1_3_9_1
 L  los_1_2_1_3_10_0
 L  los_1_2_1_3_10_1
 L  los_1_2_1_3_11_0
 L  los_1_2_1_3_11_1
 G  los_pick_1_2_1_3_0
 G  los_pick_0_1_2_0_0
 L  los_0_1_2_1_0_1
 L  los_dt_0_1_2_1_0_1
 L  los_0_1_2_1_1_1
 L  los_dt_0_1_2_1_1_1
 L  los_0_1_2_1_2_1
 L  los_dt_0_1_2_1_2_1
 L  los_0_1_2_1_9_1
 L  los_dt_0_1_2_1_9_1
 L  los_0_1_2_1_10_1
 L  los_dt_0_1_2_1_10_1
 L  los_0_1_2_1_11_1
 L  los_dt_0_1_2_1_11_1
 L  los_0_1_2_1_13_1
 L  los_dt_0_1_2_1_13_1
 G  los_pick_0_1_2_1_0
 L  los_0_1_2_2_0_1
 L  los_dt_0_1_2_2_0_1
 L  los_0_1_2_2_1_1
 L  los_dt_0_1_2_2_1_1
 L  los_0_1_2_2_2_1
 L  los_dt_0_1_2_2_2_1
 L  los_0_1_2_2_9_1
 L  los_dt_0_1_2_2_9_1
 L  los_0_1_2_2_10_1
 L  los_dt_0_1_2_2_10_1
 L  los_0_1_2_2_11_1
 L  los_dt_0_1_2_2_11_1
 L  los_0_1_2_2_13_1
 L  los_dt_0_1_2_2_13_1
 G  los_pick_0_1_2_2_0
 L  los_0_1_2_3_0_1
 L  los_0_1_2_3_1_1
 L  los_0_1_2_3_2_1
 L  los_0_1_2_3_9_1
 L  los_0_1_2_3_10_1
 L  los_0_1_2_3_11_1
 L  los_0_1_2_3_13_1
 G  los_pick_0_1_2_3_0
 G  los_pick_0_2_2_0_0
 L  los_0_2_2_1_0_1
 L  los_dt_0_2_2_1_0_1
 L  los_0_2_2_1_1_1
 L  los_dt_0_2_2_1_1_1
 L  los_0_2_2_1_2_1
 L  los_dt_0_2_2_1_2_1
 L  los_0_2_2_1_9_1
 L  los_dt_0_2_2_1_9_1
 L  los_0_2_2_1_10_1
 L  los_dt_0_2_2_1_10_1
 L  los_0_2_2_1_11_1
 L  los_dt_0_2_2_1_11_1
 L  los_0_2_2_1_13_1
 L  los_dt_0_2_2_1_13_1
 G  los_pick_0_2_2_1_0
 L  los_0_2_2_2_0_1
 L  los_dt_0_2_2_2_0_1
 L  los_0_2_2_2_1_1
 L  los_dt_0_2_2_2_1_1
 L  los_0_2_2_2_2_1
 L  los_dt_0_2_2_2_2_1
 L  los_0_2_2_2_9_1
 L  los_dt_0_2_2_2_9_1
 L  los_0_2_2_2_10_1
 L  los_dt_0_2_2_2_10_1
 L  los_0_2_2_2_11_1
 L  los_dt_0_2_2_2_11_1
 L  los_0_2_2_2_13_1
 L  los_dt_0_2_2_2_13_1
 G  los_pick_0_2_2_2_0
 L  los_0_2_2_3_0_1
 L  los_0_2_2_3_1_1
 L  los_0_2_2_3_2_1
 L  los_0_2_2_3_9_1
 L  los_0_2_2_3_10_1
 L  los_0_2_2_3_11_1
 L  los_0_2_2_3_13_1
 G  los_pick_0_2_2_3_0
 G  los_pick_1_2_2_0_0
 L  los_1_2_2_1_0_0
 L  los_1_2_2_1_0_1
 L  los_dt_1_2_2_1_0_0
 L  los_dt_1_2_2_1_0_1
 L  los_1_2_2_1_1_0
 L  los_1_2_2_1_1_1
 L  los_dt_1_2_2_1_1_0
 L  los_dt_1_2_2_1_1_1
 L  los_1_2_2_1_2_0
 L  los_1_2_2_1_2_1
 L  los_dt_1_2_2_1_2_0
 L  los_dt_1_2_2_1_2_1
 L  los_1_2_2_1_5_0
 L  los_1_2_2_1_5_1
 L  los_dt_1_2_2_1_5_0
 L  los_dt_1_2_2_1_5_1
 L  los_1_2_2_1_6_0
 L  los_1_2_2_1_6_1
 L  los_dt_1_2_2_1_6_0
 L  los_dt_1_2_2_1_6_1
 L  los_1_2_2_1_7_0
 L  los_1_2_2_1_7_1
 L  los_dt_1_2_2_1_7_0
 L  los_dt_1_2_2_1_7_1
 L  los_1_2_2_1_8_0
 L  los_1_2_2_1_8_1
 L  los_dt_1_2_2_1_8_0
 L  los_dt_1_2_2_1_8_1
 L  los_1_2_2_1_9_0
 L  los_1_2_2_1_9_1
 L  los_dt_1_2_2_1_9_0
 L  los_dt_1_2_2_1_9_1
 L  los_1_2_2_1_10_0
 L  los_1_2_2_1_10_1
 L  los_dt_1_2_2_1_10_0
 L  los_dt_1_2_2_1_10_1
 L  los_1_2_2_1_11_0
 L  los_1_2_2_1_11_1
 L  los_dt_1_2_2_1_11_0
 L  los_dt_1_2_2_1_11_1
 L  los_1_2_2_1_12_0
 L  los_1_2_2_1_12_1
 L  los_dt_1_2_2_1_12_0
 L  los_dt_1_2_2_1_12_1
 L  los_1_2_2_1_13_0
 L  los_1_2_2_1_13_1
 L  los_dt_1_2_2_1_13_0
 L  los_dt_1_2_2_1_13_1
 L  los_1_2_2_1_14_0
 L  los_1_2_2_1_14_1
 L  los_dt_1_2_2_1_14_0
 L  los_dt_1_2_2_1_14_1
 L  los_1_2_2_1_15_0
 L  los_1_2_2_1_15_1
 L  los_dt_1_2_2_1_15_0
 L  los_dt_1_2_2_1_15_1
 G  los_pick_1_2_2_1_0
 L  los_1_2_2_2_0_0
 L  los_1_2_2_2_0_1
 L  los_dt_1_2_2_2_0_0
 L  los_dt_1_2_2_2_0_1
 L  los_1_2_2_2_1_0
 L  los_1_2_2_2_1_1
 L  los_dt_1_2_2_2_1_0
 L  los_dt_1_2_2_2_1_1
 L  los_1_2_2_2_2_0
 L  los_1_2_2_2_2_1
 L  los_dt_1_2_2_2_2_0
 L  los_dt_1_2_2_2_2_1
 L  los_1_2_2_2_5_0
 L  los_1_2_2_2_5_1
 L  los_dt_1_2_2_2_5_0
 L  los_dt_1_2_2_2_5_1
 L  los_1_2_2_2_6_0
 L  los_1_2_2_2_6_1
 L  los_dt_1_2_2_2_6_0
 L  los_dt_1_2_2_2_6_1
 L  los_1_2_2_2_7_0
 L  los_1_2_2_2_7_1
 L  los_dt_1_2_2_2_7_0
 L  los_dt_1_2_2_2_7_1
 L  los_1_2_2_2_8_0
 L  los_1_2_2_2_8_1
 L  los_dt_1_2_2_2_8_0
 L  los_dt_1_2_2_2_8_1
 L  los_1_2_2_2_9_0
 L  los_1_2_2_2_9_1
 L  los_dt_1_2_2_2_9_0
 L  los_dt_1_2_2_2_9_1
 L  los_1_2_2_2_10_0
 L  los_1_2_2_2_10_1
 L  los_dt_1_2_2_2_10_0
 L  los_dt_1_2_2_2_10_1
 L  los_1_2_2_2_11_0
 L  los_1_2_2_2_11_1
 L  los_dt_1_2_2_2_11_0
 L  los_dt_1_2_2_2_11_1
 L  los_1_2_2_2_12_0
 L  los_1_2_2_2_12_1
 L  los_dt_1_2_2_2_12_0
 L  los_dt_1_2_2_2_12_1
 L  los_1_2_2_2_13_0
 L  los_1_2_2_2_13_1
 L  los_dt_1_2_2_2_13_0
 L  los_dt_1_2_2_2_13_1
 L  los_1_2_2_2_14_0
 L  los_1_2_2_2_14_1
 L  los_dt_1_2_2_2_14_0
 L  los_dt_1_2_2_2_14_1
 L  los_1_2_2_2_15_0
 L  los_1_2_2_2_15_1
 L  los_dt_1_2_2_2_15_0
 L  los_dt_1_2_2_2_15_1
 G  los_pick_1_2_2_2_0
 L  los_1_2_2_3_0_0
 L  los_1_2_2_3_0_1
 L  los_1_2_2_3_1_0
 L  los_1_2_2_3_1_1
 L  los_1_2_2_3_2_0
 L  los_1_2_2_3_2_1
 L  los_1_2_2_3_5_0
 L  los_1_2_2_3_5_1
 L  los_1_2_2_3_6_0
 L  los_1_2_2_3_6_1
 L  los_1_2_2_3_7_0
 L  los_1_2_2_3_7_1
 L  los_1_2_2_3_8_0
 L  los_1_2_2_3_8_1
 L  los_1_2_2_3_9_0
 L  los_1_2_2_3_9_1
 L  los_1_2_2_3_10_0
 L  los_1_2_2_3_10_1
 L  los_1_2_2_3_11_0
 L  los_1_2_2_3_11_1
 L  los_1_2_2_3_12_0
 L  los_1_2_2_3_12_1
 L  los_1_2_2_3_13_0
 L  los_1_2_2_3_13_1
 L  los_1_2_2_3_14_0
 L  los_1_2_2_3_14_1
 L  los_1_2_2_3_15_0
 L  los_1_2_2_3_15_1
 G  los_pick_1_2_2_3_0
 G  front_pick_0_1_0
 L  front_0_1_1_0_0
 L  front_0_1_1_1_0
 L  front_0_1_1_2_0
 L  front_0_1_1_3_0
 L  front_0_1_1_4_0
 L  front_0_1_1_5_0
 L  front_0_1_1_6_0
 L  front_0_1_1_7_0
 L  front_0_1_1_8_0
 L  front_0_1_1_9_0
 L  front_0_1_1_10_0
 L  front_0_1_1_11_0
 L  front_0_1_1_0_1
 L  front_0_1_1_1_1
 L  front_0_1_1_2_1
 L  front_0_1_1_3_1
 L  front_0_1_1_4_1
 L  front_0_1_1_5_1
 L  front_0_1_1_6_1
 L  front_0_1_1_7_1
 L  front_0_1_1_8_1
 L  front_0_1_1_9_1
 L  front_0_1_1_10_1
 L  front_0_1_1_11_1
 L  front_0_1_1_0_2
 L  front_0_1_1_1_2
 L  front_0_1_1_2_2
 L  front_0_1_1_3_2
 L  front_0_1_1_4_2
 L  front_0_1_1_5_2
 L  front_0_1_1_6_2
 L  front_0_1_1_7_2
 L  front_0_1_1_8_2
 L  front_0_1_1_9_2
 L  front_0_1_1_10_2
 L  front_0_1_1_11_2
 L  front_0_1_1_0_3
 L  front_0_1_1_1_3
 L  front_0_1_1_2_3
 L  front_0_1_1_3_3
 L  front_0_1_1_4_3
 L  front_0_1_1_5_3
 L  front_0_1_1_6_3
 L  front_0_1_1_7_3
 L  front_0_1_1_8_3
 L  front_0_1_1_9_3
 L  front_0_1_1_10_3
 L  front_0_1_1_11_3
 L  front_0_1_1_0_4
 L  front_0_1_1_1_4
 L  front_0_1_1_2_4
 L  front_0_1_1_3_4
 L  front_0_1_1_4_4
 L  front_0_1_1_5_4
 L  front_0_1_1_6_4
 L  front_0_1_1_7_4
 L  front_0_1_1_8_4
 L  front_0_1_1_9_4
 L  front_0_1_1_10_4
 L  front_0_1_1_11_4
 L  front_0_1_1_0_5
 L  front_0_1_1_1_5
 L  front_0_1_1_2_5
 L  front_0_1_1_3_5
 L  front_0_1_1_4_5
 L  front_0_1_1_5_5
 L  front_0_1_1_6_5
 L  front_0_1_1_7_5
 L  front_0_1_1_8_5
 L  front_0_1_1_9_5
 L  front_0_1_1_10_5
 L  front_0_1_1_11_5
 G  front_pick_0_1_1
 L  front_0_1_2_0_0
 L  front_0_1_2_1_0
 L  front_0_1_2_2_0
 L  front_0_1_2_3_0
 L  front_0_1_2_4_0
 L  front_0_1_2_5_0
 L  front_0_1_2_6_0
 L  front_0_1_2_7_0
 L  front_0_1_2_8_0
 L  front_0_1_2_9_0
 L  front_0_1_2_10_0
 L  front_0_1_2_11_0
 L  front_0_1_2_0_1
 L  front_0_1_2_1_1
 L  front_0_1_2_2_1
 L  front_0_1_2_3_1
 L  front_0_1_2_4_1
 L  front_0_1_2_5_1
 L  front_0_1_2_6_1
 L  front_0_1_2_7_1
 L  front_0_1_2_8_1
 L  front_0_1_2_9_1
 L  front_0_1_2_10_1
 L  front_0_1_2_11_1
 L  front_0_1_2_0_2
 L  front_0_1_2_1_2
 L  front_0_1_2_2_2
 L  front_0_1_2_3_2
 L  front_0_1_2_4_2
 L  front_0_1_2_5_2
 L  front_0_1_2_6_2
 L  front_0_1_2_7_2
 L  front_0_1_2_8_2
 L  front_0_1_2_9_2
 L  front_0_1_2_10_2
 L  front_0_1_2_11_2
 L  front_0_1_2_0_3
 L  front_0_1_2_1_3
 L  front_0_1_2_2_3
 L  front_0_1_2_3_3
 L  front_0_1_2_4_3
 L  front_0_1_2_5_3
 L  front_0_1_2_6_3
 L  front_0_1_2_7_3
 L  front_0_1_2_8_3
 L  front_0_1_2_9_3
 L  front_0_1_2_10_3
 L  front_0_1_2_11_3
 L  front_0_1_2_0_4
 L  front_0_1_2_1_4
 L  front_0_1_2_2_4
 L  front_0_1_2_3_4
 L  front_0_1_2_4_4
 L  front_0_1_2_5_4
 L  front_0_1_2_6_4
 L  front_0_1_2_7_4
 L  front_0_1_2_8_4
 L  front_0_1_2_9_4
 L  front_0_1_2_10_4
 L  front_0_1_2_11_4
 L  front_0_1_2_0_5
 L  front_0_1_2_1_5
 L  front_0_1_2_2_5
 L  front_0_1_2_3_5
 L  front_0_1_2_4_5
 L  front_0_1_2_5_5
 L  front_0_1_2_6_5
 L  front_0_1_2_7_5
 L  front_0_1_2_8_5
 L  front_0_1_2_9_5
 L  front_0_1_2_10_5
 L  front_0_1_2_11_5
 G  front_pick_0_1_2
 L  front_0_1_3_0_0
 L  front_0_1_3_1_0
 L  front_0_1_3_2_0
 L  front_0_1_3_3_0
 L  front_0_1_3_4_0
 L  front_0_1_3_5_0
 L  front_0_1_3_6_0
 L  front_0_1_3_7_0
 L  front_0_1_3_8_0
 L  front_0_1_3_9_0
 L  front_0_1_3_10_0
 L  front_0_1_3_11_0
 L  front_0_1_3_0_1
 L  front_0_1_3_1_1
 L  front_0_1_3_2_1
 L  front_0_1_3_3_1
 L  front_0_1_3_4_1
 L  front_0_1_3_5_1
 L  front_0_1_3_6_1
 L  front_0_1_3_7_1
 L  front_0_1_3_8_1
 L  front_0_1_3_9_1
 L  front_0_1_3_10_1
 L  front_0_1_3_11_1
 L  front_0_1_3_0_2
 L  front_0_1_3_1_2
 L  front_0_1_3_2_2
 L  front_0_1_3_3_2
 L  front_0_1_3_4_2
 L  front_0_1_3_5_2
 L  front_0_1_3_6_2
 L  front_0_1_3_7_2
 L  front_0_1_3_8_2
 L  front_0_1_3_9_2
 L  front_0_1_3_10_2
 L  front_0_1_3_11_2
 L  front_0_1_3_0_3
 L  front_0_1_3_1_3
 L  front_0_1_3_2_3
 L  front_0_1_3_3_3
 L  front_0_1_3_4_3
 L  front_0_1_3_5_3
 L  front_0_1_3_6_3
 L  front_0_1_3_7_3
 L  front_0_1_3_8_3
 L  front_0_1_3_9_3
 L  front_0_1_3_10_3
 L  front_0_1_3_11_3
 L  front_0_1_3_0_4
 L  front_0_1_3_1_4
 L  front_0_1_3_2_4
 L  front_0_1_3_3_4
 L  front_0_1_3_4_4
 L  front_0_1_3_5_4
 L  front_0_1_3_6_4
 L  front_0_1_3_7_4
 L  front_0_1_3_8_4
 L  front_0_1_3_9_4
 L  front_0_1_3_10_4
 L  front_0_1_3_11_4
 L  front_0_1_3_0_5
 L  front_0_1_3_1_5
 L  front_0_1_3_2_5
 L  front_0_1_3_3_5
 L  front_0_1_3_4_5
 L  front_0_1_3_5_5
 L  front_0_1_3_6_5
 L  front_0_1_3_7_5
 L  front_0_1_3_8_5
 L  front_0_1_3_9_5
 L  front_0_1_3_10_5
 L  front_0_1_3_11_5
 G  front_pick_0_1_3
 L  seg_1_0_0_0_1
 L  seg_1_0_0_3_1
 G  seg_any_1_0_0
 L  seg_1_0_1_0_0
 L  seg_1_0_1_0_1
 L  seg_1_0_1_1_0
 L  seg_1_0_1_1_1
 L  seg_1_0_1_3_0
 L  seg_1_0_1_3_1
 G  seg_any_1_0_1
 L  seg_1_0_2_0_0
 L  seg_1_0_2_0_1
 L  seg_1_0_2_1_0
 L  seg_1_0_2_1_1
 L  seg_1_0_2_3_0
 L  seg_1_0_2_3_1
 G  seg_any_1_0_2
 L  seg_1_1_0_1_1
 L  seg_1_1_0_2_1
 G  seg_any_1_1_0
 L  seg_1_1_1_0_0
 L  seg_1_1_1_0_1
 L  seg_1_1_1_1_0
 L  seg_1_1_1_1_1
 L  seg_1_1_1_2_0
 L  seg_1_1_1_2_1
 L  seg_1_1_1_3_0
 L  seg_1_1_1_3_1
 G  seg_any_1_1_1
 L  seg_1_1_2_0_0
 L  seg_1_1_2_0_1
 L  seg_1_1_2_1_0
 L  seg_1_1_2_1_1
 L  seg_1_1_2_2_0
 L  seg_1_1_2_2_1
 L  seg_1_1_2_3_0
 L  seg_1_1_2_3_1
 G  seg_any_1_1_2
 L  seg_1_2_0_0_1
 L  seg_1_2_0_1_1
 L  seg_1_2_0_2_1
 L  seg_1_2_0_3_1
 G  seg_any_1_2_0
 L  seg_1_2_1_0_0
 L  seg_1_2_1_0_1
 L  seg_1_2_1_1_0
 L  seg_1_2_1_1_1
 L  seg_1_2_1_2_0
 L  seg_1_2_1_2_1
 L  seg_1_2_1_3_0
 L  seg_1_2_1_3_1
 L  seg_1_2_1_4_0
 L  seg_1_2_1_4_1
 G  seg_any_1_2_1
 L  seg_1_2_2_0_0
 L  seg_1_2_2_0_1
 L  seg_1_2_2_1_0
 L  seg_1_2_2_1_1
 L  seg_1_2_2_2_0
 L  seg_1_2_2_2_1
 L  seg_1_2_2_3_0
 L  seg_1_2_2_3_1
 L  seg_1_2_2_4_0
 L  seg_1_2_2_4_1
 G  seg_any_1_2_2
 L  seg_2_0_0_0_1
 L  seg_2_0_0_3_1
 G  seg_any_2_0_0
 L  seg_2_0_1_0_0
 L  seg_2_0_1_0_1
 L  seg_2_0_1_1_0
 L  seg_2_0_1_1_1
 L  seg_2_0_1_3_0
 L  seg_2_0_1_3_1
 G  seg_any_2_0_1
 L  seg_2_0_2_0_0
 L  seg_2_0_2_0_1
 L  seg_2_0_2_1_0
 L  seg_2_0_2_1_1
 L  seg_2_0_2_3_0
 L  seg_2_0_2_3_1
 G  seg_any_2_0_2
 L  seg_2_1_0_1_1
 L  seg_2_1_0_2_1
 G  seg_any_2_1_0
 L  seg_2_1_1_0_0
 L  seg_2_1_1_0_1
 L  seg_2_1_1_1_0
 L  seg_2_1_1_1_1
 L  seg_2_1_1_2_0
 L  seg_2_1_1_2_1
 L  seg_2_1_1_3_0
 L  seg_2_1_1_3_1
 G  seg_any_2_1_1
 L  seg_2_1_2_0_0
 L  seg_2_1_2_0_1
 L  seg_2_1_2_1_0
 L  seg_2_1_2_1_1
 L  seg_2_1_2_2_0
 L  seg_2_1_2_2_1
 L  seg_2_1_2_3_0
 L  seg_2_1_2_3_1
 G  seg_any_2_1_2
 L  seg_2_2_0_0_1
 L  seg_2_2_0_1_1
 L  seg_2_2_0_2_1
 L  seg_2_2_0_3_1
 G  seg_any_2_2_0
 L  seg_2_2_1_0_0
 L  seg_2_2_1_0_1
 L  seg_2_2_1_1_0
 L  seg_2_2_1_1_1
 L  seg_2_2_1_2_0
 L  seg_2_2_1_2_1
 L  seg_2_2_1_3_0
 L  seg_2_2_1_3_1
 L  seg_2_2_1_4_0
 L  seg_2_2_1_4_1
 G  seg_any_2_2_1
 L  seg_2_2_2_0_0
 L  seg_2_2_2_0_1
 L  seg_2_2_2_1_0
 L  seg_2_2_2_1_1
 L  seg_2_2_2_2_0
 L  seg_2_2_2_2_1
 L  seg_2_2_2_3_0
 L  seg_2_2_2_3_1
 L  seg_2_2_2_4_0
 L  seg_2_2_2_4_1
 G  seg_any_2_2_2
 L  sweep_0_1_0_xp_2
 L  sweep_0_1_0_yp_2
 G  sweep_any_0_1_0
 L  sweep_0_2_0_xp_2
 L  sweep_0_2_0_yp_2
 G  sweep_any_0_2_0
 L  sweep_1_2_0_xp_2
 G  sweep_any_1_2_0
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
 L  sweep_0_2_1_xp_0
 L  sweep_0_2_1_xp_1
 L  sweep_0_2_1_xp_2
 L  sweep_0_2_1_xn_0
 L  sweep_0_2_1_xn_1
 L  sweep_0_2_1_xn_2
 L  sweep_0_2_1_yp_0
 L  sweep_0_2_1_yp_1
 L  sweep_0_2_1_yp_2
 L  sweep_0_2_1_yn_0
 L  sweep_0_2_1_yn_1
 L  sweep_0_2_1_yn_2
 G  sweep_any_0_2_1
 L  sweep_1_2_1_xp_0
 L  sweep_1_2_1_xp_1
 L  sweep_1_2_1_xp_2
 L  sweep_1_2_1_xn_0
 L  sweep_1_2_1_xn_1
 L  sweep_1_2_1_xn_2
 L  sweep_1_2_1_yp_0
 L  sweep_1_2_1_yp_1
 L  sweep_1_2_1_yp_2
 L  sweep_1_2_1_yn_0
 L  sweep_1_2_1_yn_1
 L  sweep_1_2_1_yn_2
 G  sweep_any_1_2_1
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
 L  sweep_0_2_2_xp_0
 L  sweep_0_2_2_xp_1
 L  sweep_0_2_2_xp_2
 L  sweep_0_2_2_xn_0
 L  sweep_0_2_2_xn_1
 L  sweep_0_2_2_xn_2
 L  sweep_0_2_2_yp_0
 L  sweep_0_2_2_yp_1
 L  sweep_0_2_2_yp_2
 L  sweep_0_2_2_yn_0
 L  sweep_0_2_2_yn_1
 L  sweep_0_2_2_yn_2
 G  sweep_any_0_2_2
 L  sweep_1_2_2_xp_0
 L  sweep_1_2_2_xp_1
 L  sweep_1_2_2_xp_2
 L  sweep_1_2_2_xn_0
 L  sweep_1_2_2_xn_1
 L  sweep_1_2_2_xn_2
 L  sweep_1_2_2_yp_0
 L  sweep_1_2_2_yp_1
 L  sweep_1_2_2_yp_2
 L  sweep_1_2_2_yn_0
 L  sweep_1_2_2_yn_1
 L  sweep_1_2_2_yn_2
 G  sweep_any_1_2_2
 E  wq_one
 G  wN_left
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
 E  wvisit_0
 G  wN_0
 L  target_1_2_0
 L  target_1_2_1
 L  target_1_2_2
 L  target_1_2_3
 L  target_1_3_0
 L  target_1_3_1
 L  target_1_3_2
 L  target_1_3_3
 E  wvisit_1
 G  wN_1
 L  wcost_0_0_0
 L  wcost_0_0_1
 L  wcost_0_0_2
 L  wcost_0_0_3
 L  wcost_0_0_4
 L  wcost_0_0_5
 L  wcost_0_0_6
 L  wcost_0_0_7
 L  wcost_0_0_8
 L  wcost_0_0_9
 L  wcost_0_0_10
 L  wcost_0_0_11
 L  wcost_0_0_12
 L  wcost_0_0_13
 L  wcost_0_0_14
 L  wcost_0_0_15
 L  wcost_1_0_0
 L  wcost_1_0_1
 L  wcost_1_0_2
 L  wcost_1_0_3
 L  wcost_1_0_4
 L  wcost_1_0_5
 L  wcost_1_0_6
 L  wcost_1_0_7
 L  wcost_1_0_8
 L  wcost_1_0_9
 L  wcost_1_0_10
 L  wcost_1_0_11
 L  wcost_1_0_12
 L  wcost_1_0_13
 L  wcost_1_0_14
 L  wcost_1_0_15
 E  west_def
 G  dpsiabs_p_0_0
 G  dpsiabs_n_0_0
 G  dpsiabs_p_0_1
 G  dpsiabs_n_0_1
 G  dpsiabs_p_0_2
 G  dpsiabs_n_0_2
 G  aabs_p_1_0
 G  aabs_n_1_0
 G  dpsiabs_p_1_0
 G  dpsiabs_n_1_0
 G  aabs_p_1_1
 G  aabs_n_1_1
 G  dpsiabs_p_1_1
 G  dpsiabs_n_1_1
 G  aabs_p_1_2
 G  aabs_n_1_2
 G  dpsiabs_p_1_2
 G  dpsiabs_n_1_2
 G  aabs_p_2_0
 G  aabs_n_2_0
 G  dpsiabs_p_2_0
 G  dpsiabs_n_2_0
 G  aabs_p_2_1
 G  aabs_n_2_1
 G  dpsiabs_p_2_1
 G  dpsiabs_n_2_1
 G  aabs_p_2_2
 G  aabs_n_2_2
 G  dpsiabs_p_2_2
 G  dpsiabs_n_2_2
 E  rest_1
 E  rest_2
COLUMNS
    rx_0_0    dx_def_0_0  1
    rx_0_0    cone_0_2_0_8_0  0.4999999999999998
    ry_0_0    dy_def_0_0  1
    ry_0_0    cone_0_2_0_8_0  -0.8660254037844387
    xi_0_0    sigma_def_0_0  -4
    xi_0_0    speed_update_0_0  -1
    rx_0_1    dx_def_0_0  -1
    rx_0_1    dx_def_0_1  1
    rx_0_1    cone_0_1_1_0_0  0.4999999999999998
    rx_0_1    cone_0_1_1_0_1  -0.9238795325112872
    rx_0_1    cone_0_1_1_0_5  0.4999999999999998
    rx_0_1    cone_0_1_1_1_5  0.8660254037844385
    rx_0_1    cone_0_1_1_2_0  -0.4999999999999999
    rx_0_1    cone_0_1_1_2_5  1
    rx_0_1    cone_0_1_1_3_0  -0.8660254037844387
    rx_0_1    cone_0_1_1_3_5  0.8660254037844385
    rx_0_1    cone_0_1_1_4_0  -1
    rx_0_1    cone_0_1_1_4_5  0.5000000000000003
    rx_0_1    cone_0_1_1_5_0  -0.8660254037844384
    rx_0_1    cone_0_1_1_5_3  0.9238795325112863
    rx_0_1    cone_0_1_1_5_4  0.9914448613738107
    rx_0_1    cone_0_1_1_6_0  -0.4999999999999998
    rx_0_1    cone_0_1_1_6_1  0.9238795325112864
    rx_0_1    cone_0_1_1_6_2  0.9914448613738106
    rx_0_1    cone_0_1_1_6_3  0.9914448613738105
    rx_0_1    cone_0_1_1_6_4  0.9238795325112864
    rx_0_1    cone_0_1_1_6_5  -0.5000000000000002
    rx_0_1    cone_0_1_1_7_1  0.9914448613738103
    rx_0_1    cone_0_1_1_7_2  0.9238795325112867
    rx_0_1    cone_0_1_1_7_3  0.793353340291236
    rx_0_1    cone_0_1_1_7_4  0.6087614290087191
    rx_0_1    cone_0_1_1_7_5  -0.8660254037844384
    rx_0_1    cone_0_1_1_8_0  0.4999999999999998
    rx_0_1    cone_0_1_1_8_1  0.793353340291236
    rx_0_1    cone_0_1_1_8_2  0.6087614290087194
    rx_0_1    cone_0_1_1_8_3  0.3826834323650912
    rx_0_1    cone_0_1_1_8_4  0.13052619222005
    rx_0_1    cone_0_1_1_8_5  -1
    rx_0_1    cone_0_1_1_9_0  0.8660254037844384
    rx_0_1    cone_0_1_1_9_1  0.3826834323650911
    rx_0_1    cone_0_1_1_9_2  0.13052619222005146
    rx_0_1    cone_0_1_1_9_3  -0.13052619222005224
    rx_0_1    cone_0_1_1_9_4  -0.38268343236508773
    rx_0_1    cone_0_1_1_9_5  -0.8660254037844389
    rx_0_1    cone_0_1_1_10_0  1
    rx_0_1    cone_0_1_1_10_1  -0.13052619222005038
    rx_0_1    cone_0_1_1_10_2  -0.3826834323650908
    rx_0_1    cone_0_1_1_10_3  -0.6087614290087194
    rx_0_1    cone_0_1_1_10_4  -0.7933533402912352
    rx_0_1    cone_0_1_1_10_5  -0.5000000000000006
    rx_0_1    cone_0_1_1_11_0  0.8660254037844389
    rx_0_1    cone_0_1_1_11_1  -0.6087614290087217
    rx_0_1    cone_0_1_1_11_2  -0.7933533402912338
    rx_0_1    cone_0_1_1_11_3  -0.9238795325112863
    rx_0_1    cone_0_2_1_0_0  0.4999999999999998
    rx_0_1    cone_0_2_1_0_1  -0.9238795325112872
    rx_0_1    cone_0_2_1_0_5  0.4999999999999998
    rx_0_1    cone_0_2_1_1_5  0.8660254037844385
    rx_0_1    cone_0_2_1_2_0  -0.4999999999999999
    rx_0_1    cone_0_2_1_2_5  1
    rx_0_1    cone_0_2_1_3_0  -0.8660254037844387
    rx_0_1    cone_0_2_1_3_5  0.8660254037844385
    rx_0_1    cone_0_2_1_4_0  -1
    rx_0_1    cone_0_2_1_4_5  0.5000000000000003
    rx_0_1    cone_0_2_1_5_0  -0.8660254037844384
    rx_0_1    cone_0_2_1_5_3  0.9238795325112863
    rx_0_1    cone_0_2_1_5_4  0.9914448613738107
    rx_0_1    cone_0_2_1_6_0  -0.4999999999999998
    rx_0_1    cone_0_2_1_6_1  0.9238795325112864
    rx_0_1    cone_0_2_1_6_2  0.9914448613738106
    rx_0_1    cone_0_2_1_6_3  0.9914448613738105
    rx_0_1    cone_0_2_1_6_4  0.9238795325112864
    rx_0_1    cone_0_2_1_6_5  -0.5000000000000002
    rx_0_1    cone_0_2_1_7_1  0.9914448613738103
    rx_0_1    cone_0_2_1_7_2  0.9238795325112867
    rx_0_1    cone_0_2_1_7_3  0.793353340291236
    rx_0_1    cone_0_2_1_7_4  0.6087614290087191
    rx_0_1    cone_0_2_1_7_5  -0.8660254037844384
    rx_0_1    cone_0_2_1_8_0  0.4999999999999998
    rx_0_1    cone_0_2_1_8_1  0.793353340291236
    rx_0_1    cone_0_2_1_8_2  0.6087614290087194
    rx_0_1    cone_0_2_1_8_3  0.3826834323650912
    rx_0_1    cone_0_2_1_8_4  0.13052619222005
    rx_0_1    cone_0_2_1_8_5  -1
    rx_0_1    cone_0_2_1_9_0  0.8660254037844384
    rx_0_1    cone_0_2_1_9_1  0.3826834323650911
    rx_0_1    cone_0_2_1_9_2  0.13052619222005146
    rx_0_1    cone_0_2_1_9_3  -0.13052619222005224
    rx_0_1    cone_0_2_1_9_4  -0.38268343236508773
    rx_0_1    cone_0_2_1_9_5  -0.8660254037844389
    rx_0_1    cone_0_2_1_10_0  1
    rx_0_1    cone_0_2_1_10_1  -0.13052619222005038
    rx_0_1    cone_0_2_1_10_2  -0.3826834323650908
    rx_0_1    cone_0_2_1_10_3  -0.6087614290087194
    rx_0_1    cone_0_2_1_10_4  -0.7933533402912352
    rx_0_1    cone_0_2_1_10_5  -0.5000000000000006
    rx_0_1    cone_0_2_1_11_0  0.8660254037844389
    rx_0_1    cone_0_2_1_11_1  -0.6087614290087217
    rx_0_1    cone_0_2_1_11_2  -0.7933533402912338
    rx_0_1    cone_0_2_1_11_3  -0.9238795325112863
    rx_0_1    front_0_1_1_0_0  0.49999999999999994
    rx_0_1    front_0_1_1_2_0  -0.49999999999999994
    rx_0_1    front_0_1_1_3_0  -0.8660254037844387
    rx_0_1    front_0_1_1_4_0  -1
    rx_0_1    front_0_1_1_5_0  -0.8660254037844384
    rx_0_1    front_0_1_1_6_0  -0.49999999999999994
    rx_0_1    front_0_1_1_8_0  0.4999999999999998
    rx_0_1    front_0_1_1_9_0  0.8660254037844384
    rx_0_1    front_0_1_1_10_0  1
    rx_0_1    front_0_1_1_11_0  0.866025403784439
    rx_0_1    front_0_1_1_0_1  -0.9238795325112868
    rx_0_1    front_0_1_1_1_1  -0.9914448613738104
    rx_0_1    front_0_1_1_2_1  -0.7933533402912352
    rx_0_1    front_0_1_1_3_1  -0.3826834323650898
    rx_0_1    front_0_1_1_4_1  0.13052619222005135
    rx_0_1    front_0_1_1_5_1  0.6087614290087209
    rx_0_1    front_0_1_1_6_1  0.9238795325112868
    rx_0_1    front_0_1_1_7_1  0.9914448613738104
    rx_0_1    front_0_1_1_8_1  0.7933533402912356
    rx_0_1    front_0_1_1_9_1  0.38268343236509
    rx_0_1    front_0_1_1_10_1  -0.13052619222005146
    rx_0_1    front_0_1_1_11_1  -0.6087614290087199
    rx_0_1    front_0_1_1_0_2  -0.9914448613738104
    rx_0_1    front_0_1_1_1_2  -0.9238795325112868
    rx_0_1    front_0_1_1_2_2  -0.6087614290087208
    rx_0_1    front_0_1_1_3_2  -0.13052619222005138
    rx_0_1    front_0_1_1_4_2  0.38268343236508984
    rx_0_1    front_0_1_1_5_2  0.793353340291235
    rx_0_1    front_0_1_1_6_2  0.9914448613738106
    rx_0_1    front_0_1_1_7_2  0.9238795325112866
    rx_0_1    front_0_1_1_8_2  0.6087614290087209
    rx_0_1    front_0_1_1_9_2  0.13052619222005224
    rx_0_1    front_0_1_1_10_2  -0.3826834323650894
    rx_0_1    front_0_1_1_11_2  -0.7933533402912346
    rx_0_1    front_0_1_1_0_3  -0.9914448613738106
    rx_0_1    front_0_1_1_1_3  -0.7933533402912352
    rx_0_1    front_0_1_1_2_3  -0.38268343236508984
    rx_0_1    front_0_1_1_3_3  0.13052619222005124
    rx_0_1    front_0_1_1_4_3  0.6087614290087204
    rx_0_1    front_0_1_1_5_3  0.9238795325112868
    rx_0_1    front_0_1_1_6_3  0.9914448613738104
    rx_0_1    front_0_1_1_7_3  0.7933533402912356
    rx_0_1    front_0_1_1_8_3  0.3826834323650899
    rx_0_1    front_0_1_1_9_3  -0.13052619222005146
    rx_0_1    front_0_1_1_10_3  -0.6087614290087205
    rx_0_1    front_0_1_1_11_3  -0.9238795325112867
    rx_0_1    front_0_1_1_0_4  -0.9238795325112867
    rx_0_1    front_0_1_1_1_4  -0.6087614290087208
    rx_0_1    front_0_1_1_2_4  -0.13052619222005188
    rx_0_1    front_0_1_1_3_4  0.3826834323650905
    rx_0_1    front_0_1_1_4_4  0.793353340291235
    rx_0_1    front_0_1_1_5_4  0.9914448613738106
    rx_0_1    front_0_1_1_6_4  0.9238795325112867
    rx_0_1    front_0_1_1_7_4  0.6087614290087209
    rx_0_1    front_0_1_1_8_4  0.13052619222005152
    rx_0_1    front_0_1_1_9_4  -0.38268343236508884
    rx_0_1    front_0_1_1_10_4  -0.7933533402912348
    rx_0_1    front_0_1_1_11_4  -0.9914448613738103
    rx_0_1    front_0_1_1_0_5  0.49999999999999994
    rx_0_1    front_0_1_1_1_5  0.8660254037844386
    rx_0_1    front_0_1_1_2_5  1
    rx_0_1    front_0_1_1_3_5  0.8660254037844384
    rx_0_1    front_0_1_1_4_5  0.5000000000000003
    rx_0_1    front_0_1_1_6_5  -0.5000000000000001
    rx_0_1    front_0_1_1_7_5  -0.8660254037844384
    rx_0_1    front_0_1_1_8_5  -1
    rx_0_1    front_0_1_1_9_5  -0.866025403784439
    rx_0_1    front_0_1_1_10_5  -0.5000000000000004
    rx_0_1    sweep_0_1_0_xp_2  -1
    rx_0_1    sweep_0_2_0_xp_2  -1
    rx_0_1    sweep_0_1_1_xp_0  -1
    rx_0_1    sweep_0_1_1_xp_1  -1
    rx_0_1    sweep_0_1_1_xn_0  1
    rx_0_1    sweep_0_1_1_xn_1  1
    rx_0_1    sweep_0_2_1_xp_0  -1
    rx_0_1    sweep_0_2_1_xp_1  -1
    rx_0_1    sweep_0_2_1_xn_0  1
    rx_0_1    sweep_0_2_1_xn_1  1
    ry_0_1    dy_def_0_0  -1
    ry_0_1    dy_def_0_1  1
    ry_0_1    cone_0_1_1_0_0  0.8660254037844387
    ry_0_1    cone_0_1_1_0_1  0.38268343236508895
    ry_0_1    cone_0_1_1_0_5  -0.8660254037844387
    ry_0_1    cone_0_1_1_1_0  1
    ry_0_1    cone_0_1_1_1_5  -0.5000000000000001
    ry_0_1    cone_0_1_1_2_0  0.8660254037844387
    ry_0_1    cone_0_1_1_3_0  0.4999999999999998
    ry_0_1    cone_0_1_1_3_5  0.5000000000000003
    ry_0_1    cone_0_1_1_4_5  0.8660254037844385
    ry_0_1    cone_0_1_1_5_0  -0.5000000000000004
    ry_0_1    cone_0_1_1_5_3  -0.38268343236509106
    ry_0_1    cone_0_1_1_5_4  -0.1305261922200492
    ry_0_1    cone_0_1_1_5_5  1
    ry_0_1    cone_0_1_1_6_0  -0.8660254037844387
    ry_0_1    cone_0_1_1_6_1  -0.3826834323650905
    ry_0_1    cone_0_1_1_6_2  -0.1305261922200499
    ry_0_1    cone_0_1_1_6_3  0.13052619222005132
    ry_0_1    cone_0_1_1_6_4  0.3826834323650906
    ry_0_1    cone_0_1_1_6_5  0.8660254037844386
    ry_0_1    cone_0_1_1_7_0  -1
    ry_0_1    cone_0_1_1_7_1  0.1305261922200525
    ry_0_1    cone_0_1_1_7_2  0.3826834323650897
    ry_0_1    cone_0_1_1_7_3  0.6087614290087194
    ry_0_1    cone_0_1_1_7_4  0.7933533402912364
    ry_0_1    cone_0_1_1_7_5  0.5000000000000006
    ry_0_1    cone_0_1_1_8_0  -0.8660254037844387
    ry_0_1    cone_0_1_1_8_1  0.6087614290087197
    ry_0_1    cone_0_1_1_8_2  0.7933533402912362
    ry_0_1    cone_0_1_1_8_3  0.9238795325112862
    ry_0_1    cone_0_1_1_8_4  0.9914448613738106
    ry_0_1    cone_0_1_1_9_0  -0.5000000000000006
    ry_0_1    cone_0_1_1_9_1  0.9238795325112862
    ry_0_1    cone_0_1_1_9_2  0.9914448613738105
    ry_0_1    cone_0_1_1_9_3  0.9914448613738105
    ry_0_1    cone_0_1_1_9_4  0.9238795325112876
    ry_0_1    cone_0_1_1_9_5  -0.4999999999999994
    ry_0_1    cone_0_1_1_10_1  0.9914448613738106
    ry_0_1    cone_0_1_1_10_2  0.9238795325112864
    ry_0_1    cone_0_1_1_10_3  0.7933533402912362
    ry_0_1    cone_0_1_1_10_4  0.6087614290087204
    ry_0_1    cone_0_1_1_10_5  -0.8660254037844384
    ry_0_1    cone_0_1_1_11_0  0.4999999999999994
    ry_0_1    cone_0_1_1_11_1  0.7933533402912344
    ry_0_1    cone_0_1_1_11_2  0.6087614290087223
    ry_0_1    cone_0_1_1_11_3  0.38268343236509084
    ry_0_1    cone_0_1_1_11_5  -1
    ry_0_1    cone_0_2_1_0_0  0.8660254037844387
    ry_0_1    cone_0_2_1_0_1  0.38268343236508895
    ry_0_1    cone_0_2_1_0_5  -0.8660254037844387
    ry_0_1    cone_0_2_1_1_0  1
    ry_0_1    cone_0_2_1_1_5  -0.5000000000000001
    ry_0_1    cone_0_2_1_2_0  0.8660254037844387
    ry_0_1    cone_0_2_1_3_0  0.4999999999999998
    ry_0_1    cone_0_2_1_3_5  0.5000000000000003
    ry_0_1    cone_0_2_1_4_5  0.8660254037844385
    ry_0_1    cone_0_2_1_5_0  -0.5000000000000004
    ry_0_1    cone_0_2_1_5_3  -0.38268343236509106
    ry_0_1    cone_0_2_1_5_4  -0.1305261922200492
    ry_0_1    cone_0_2_1_5_5  1
    ry_0_1    cone_0_2_1_6_0  -0.8660254037844387
    ry_0_1    cone_0_2_1_6_1  -0.3826834323650905
    ry_0_1    cone_0_2_1_6_2  -0.1305261922200499
    ry_0_1    cone_0_2_1_6_3  0.13052619222005132
    ry_0_1    cone_0_2_1_6_4  0.3826834323650906
    ry_0_1    cone_0_2_1_6_5  0.8660254037844386
    ry_0_1    cone_0_2_1_7_0  -1
    ry_0_1    cone_0_2_1_7_1  0.1305261922200525
    ry_0_1    cone_0_2_1_7_2  0.3826834323650897
    ry_0_1    cone_0_2_1_7_3  0.6087614290087194
    ry_0_1    cone_0_2_1_7_4  0.7933533402912364
    ry_0_1    cone_0_2_1_7_5  0.5000000000000006
    ry_0_1    cone_0_2_1_8_0  -0.8660254037844387
    ry_0_1    cone_0_2_1_8_1  0.6087614290087197
    ry_0_1    cone_0_2_1_8_2  0.7933533402912362
    ry_0_1    cone_0_2_1_8_3  0.9238795325112862
    ry_0_1    cone_0_2_1_8_4  0.9914448613738106
    ry_0_1    cone_0_2_1_9_0  -0.5000000000000006
    ry_0_1    cone_0_2_1_9_1  0.9238795325112862
    ry_0_1    cone_0_2_1_9_2  0.9914448613738105
    ry_0_1    cone_0_2_1_9_3  0.9914448613738105
    ry_0_1    cone_0_2_1_9_4  0.9238795325112876
    ry_0_1    cone_0_2_1_9_5  -0.4999999999999994
    ry_0_1    cone_0_2_1_10_1  0.9914448613738106
    ry_0_1    cone_0_2_1_10_2  0.9238795325112864
    ry_0_1    cone_0_2_1_10_3  0.7933533402912362
    ry_0_1    cone_0_2_1_10_4  0.6087614290087204
    ry_0_1    cone_0_2_1_10_5  -0.8660254037844384
    ry_0_1    cone_0_2_1_11_0  0.4999999999999994
    ry_0_1    cone_0_2_1_11_1  0.7933533402912344
    ry_0_1    cone_0_2_1_11_2  0.6087614290087223
    ry_0_1    cone_0_2_1_11_3  0.38268343236509084
    ry_0_1    cone_0_2_1_11_5  -1
    ry_0_1    front_0_1_1_0_0  0.8660254037844387
    ry_0_1    front_0_1_1_1_0  1
    ry_0_1    front_0_1_1_2_0  0.8660254037844387
    ry_0_1    front_0_1_1_3_0  0.49999999999999994
    ry_0_1    front_0_1_1_5_0  -0.5000000000000002
    ry_0_1    front_0_1_1_6_0  -0.8660254037844387
    ry_0_1    front_0_1_1_7_0  -1
    ry_0_1    front_0_1_1_8_0  -0.8660254037844387
    ry_0_1    front_0_1_1_9_0  -0.5000000000000004
    ry_0_1    front_0_1_1_11_0  0.4999999999999994
    ry_0_1    front_0_1_1_0_1  0.3826834323650898
    ry_0_1    front_0_1_1_1_1  -0.13052619222005132
    ry_0_1    front_0_1_1_2_1  -0.6087614290087208
    ry_0_1    front_0_1_1_3_1  -0.9238795325112868
    ry_0_1    front_0_1_1_4_1  -0.9914448613738104
    ry_0_1    front_0_1_1_5_1  -0.7933533402912349
    ry_0_1    front_0_1_1_6_1  -0.3826834323650895
    ry_0_1    front_0_1_1_7_1  0.13052619222005124
    ry_0_1    front_0_1_1_8_1  0.6087614290087202
    ry_0_1    front_0_1_1_9_1  0.9238795325112866
    ry_0_1    front_0_1_1_10_1  0.9914448613738104
    ry_0_1    front_0_1_1_11_1  0.7933533402912357
    ry_0_1    front_0_1_1_0_2  0.13052619222005132
    ry_0_1    front_0_1_1_1_2  -0.3826834323650898
    ry_0_1    front_0_1_1_2_2  -0.7933533402912352
    ry_0_1    front_0_1_1_3_2  -0.9914448613738104
    ry_0_1    front_0_1_1_4_2  -0.9238795325112867
    ry_0_1    front_0_1_1_5_2  -0.6087614290087207
    ry_0_1    front_0_1_1_6_2  -0.13052619222005152
    ry_0_1    front_0_1_1_7_2  0.38268343236509
    ry_0_1    front_0_1_1_8_2  0.7933533402912349
    ry_0_1    front_0_1_1_9_2  0.9914448613738103
    ry_0_1    front_0_1_1_10_2  0.9238795325112868
    ry_0_1    front_0_1_1_11_2  0.6087614290087212
    ry_0_1    front_0_1_1_0_3  -0.13052619222005132
    ry_0_1    front_0_1_1_1_3  -0.6087614290087208
    ry_0_1    front_0_1_1_2_3  -0.9238795325112867
    ry_0_1    front_0_1_1_3_3  -0.9914448613738104
    ry_0_1    front_0_1_1_4_3  -0.7933533402912353
    ry_0_1    front_0_1_1_5_3  -0.3826834323650895
    ry_0_1    front_0_1_1_6_3  0.13052619222005124
    ry_0_1    front_0_1_1_7_3  0.6087614290087202
    ry_0_1    front_0_1_1_8_3  0.9238795325112867
    ry_0_1    front_0_1_1_9_3  0.9914448613738104
    ry_0_1    front_0_1_1_10_3  0.7933533402912353
    ry_0_1    front_0_1_1_11_3  0.3826834323650902
    ry_0_1    front_0_1_1_0_4  -0.38268343236508984
    ry_0_1    front_0_1_1_1_4  -0.7933533402912352
    ry_0_1    front_0_1_1_2_4  -0.9914448613738104
    ry_0_1    front_0_1_1_3_4  -0.9238795325112864
    ry_0_1    front_0_1_1_4_4  -0.6087614290087207
    ry_0_1    front_0_1_1_5_4  -0.13052619222005152
    ry_0_1    front_0_1_1_6_4  0.38268343236509017
    ry_0_1    front_0_1_1_7_4  0.7933533402912349
    ry_0_1    front_0_1_1_8_4  0.9914448613738106
    ry_0_1    front_0_1_1_9_4  0.9238795325112871
    ry_0_1    front_0_1_1_10_4  0.6087614290087211
    ry_0_1    front_0_1_1_11_4  0.13052619222005268
    ry_0_1    front_0_1_1_0_5  -0.8660254037844387
    ry_0_1    front_0_1_1_1_5  -0.5000000000000001
    ry_0_1    front_0_1_1_3_5  0.5000000000000002
    ry_0_1    front_0_1_1_4_5  0.8660254037844384
    ry_0_1    front_0_1_1_5_5  1
    ry_0_1    front_0_1_1_6_5  0.8660254037844386
    ry_0_1    front_0_1_1_7_5  0.5000000000000004
    ry_0_1    front_0_1_1_9_5  -0.4999999999999994
    ry_0_1    front_0_1_1_10_5  -0.8660254037844384
    ry_0_1    front_0_1_1_11_5  -1
    ry_0_1    sweep_0_1_0_yp_2  -1
    ry_0_1    sweep_0_2_0_yp_2  -1
    ry_0_1    sweep_0_1_1_yp_0  -1
    ry_0_1    sweep_0_1_1_yp_1  -1
    ry_0_1    sweep_0_1_1_yn_0  1
    ry_0_1    sweep_0_1_1_yn_1  1
    ry_0_1    sweep_0_2_1_yp_0  -1
    ry_0_1    sweep_0_2_1_yp_1  -1
    ry_0_1    sweep_0_2_1_yn_0  1
    ry_0_1    sweep_0_2_1_yn_1  1
    xi_0_1    speed_update_0_0  1
    xi_0_1    sigma_def_0_1  -4
    xi_0_1    speed_update_0_1  -1
    rx_0_2    dx_def_0_1  -1
    rx_0_2    dx_def_0_2  1
    rx_0_2    cone_0_1_2_0_0  0.4999999999999998
    rx_0_2    cone_0_1_2_0_1  -0.9238795325112872
    rx_0_2    cone_0_1_2_0_5  0.4999999999999998
    rx_0_2    cone_0_1_2_1_5  0.8660254037844385
    rx_0_2    cone_0_1_2_2_0  -0.4999999999999999
    rx_0_2    cone_0_1_2_2_5  1
    rx_0_2    cone_0_1_2_3_0  -0.8660254037844387
    rx_0_2    cone_0_1_2_3_5  0.8660254037844385
    rx_0_2    cone_0_1_2_4_0  -1
    rx_0_2    cone_0_1_2_4_5  0.5000000000000003
    rx_0_2    cone_0_1_2_5_0  -0.8660254037844384
    rx_0_2    cone_0_1_2_5_3  0.9238795325112863
    rx_0_2    cone_0_1_2_5_4  0.9914448613738107
    rx_0_2    cone_0_1_2_6_0  -0.4999999999999998
    rx_0_2    cone_0_1_2_6_1  0.9238795325112864
    rx_0_2    cone_0_1_2_6_2  0.9914448613738106
    rx_0_2    cone_0_1_2_6_3  0.9914448613738105
    rx_0_2    cone_0_1_2_6_4  0.9238795325112864
    rx_0_2    cone_0_1_2_6_5  -0.5000000000000002
    rx_0_2    cone_0_1_2_7_1  0.9914448613738103
    rx_0_2    cone_0_1_2_7_2  0.9238795325112867
    rx_0_2    cone_0_1_2_7_3  0.793353340291236
    rx_0_2    cone_0_1_2_7_4  0.6087614290087191
    rx_0_2    cone_0_1_2_7_5  -0.8660254037844384
    rx_0_2    cone_0_1_2_8_0  0.4999999999999998
    rx_0_2    cone_0_1_2_8_1  0.793353340291236
    rx_0_2    cone_0_1_2_8_2  0.6087614290087194
    rx_0_2    cone_0_1_2_8_3  0.3826834323650912
    rx_0_2    cone_0_1_2_8_4  0.13052619222005
    rx_0_2    cone_0_1_2_8_5  -1
    rx_0_2    cone_0_1_2_9_0  0.8660254037844384
    rx_0_2    cone_0_1_2_9_1  0.3826834323650911
    rx_0_2    cone_0_1_2_9_2  0.13052619222005146
    rx_0_2    cone_0_1_2_9_3  -0.13052619222005224
    rx_0_2    cone_0_1_2_9_4  -0.38268343236508773
    rx_0_2    cone_0_1_2_9_5  -0.8660254037844389
    rx_0_2    cone_0_1_2_10_0  1
    rx_0_2    cone_0_1_2_10_1  -0.13052619222005038
    rx_0_2    cone_0_1_2_10_2  -0.3826834323650908
    rx_0_2    cone_0_1_2_10_3  -0.6087614290087194
    rx_0_2    cone_0_1_2_10_4  -0.7933533402912352
    rx_0_2    cone_0_1_2_10_5  -0.5000000000000006
    rx_0_2    cone_0_1_2_11_0  0.8660254037844389
    rx_0_2    cone_0_1_2_11_1  -0.6087614290087217
    rx_0_2    cone_0_1_2_11_2  -0.7933533402912338
    rx_0_2    cone_0_1_2_11_3  -0.9238795325112863
    rx_0_2    cone_0_2_2_0_0  0.4999999999999998
    rx_0_2    cone_0_2_2_0_1  -0.9238795325112872
    rx_0_2    cone_0_2_2_0_5  0.4999999999999998
    rx_0_2    cone_0_2_2_1_5  0.8660254037844385
    rx_0_2    cone_0_2_2_2_0  -0.4999999999999999
    rx_0_2    cone_0_2_2_2_5  1
    rx_0_2    cone_0_2_2_3_0  -0.8660254037844387
    rx_0_2    cone_0_2_2_3_5  0.8660254037844385
    rx_0_2    cone_0_2_2_4_0  -1
    rx_0_2    cone_0_2_2_4_5  0.5000000000000003
    rx_0_2    cone_0_2_2_5_0  -0.8660254037844384
    rx_0_2    cone_0_2_2_5_3  0.9238795325112863
    rx_0_2    cone_0_2_2_5_4  0.9914448613738107
    rx_0_2    cone_0_2_2_6_0  -0.4999999999999998
    rx_0_2    cone_0_2_2_6_1  0.9238795325112864
    rx_0_2    cone_0_2_2_6_2  0.9914448613738106
    rx_0_2    cone_0_2_2_6_3  0.9914448613738105
    rx_0_2    cone_0_2_2_6_4  0.9238795325112864
    rx_0_2    cone_0_2_2_6_5  -0.5000000000000002
    rx_0_2    cone_0_2_2_7_1  0.9914448613738103
    rx_0_2    cone_0_2_2_7_2  0.9238795325112867
    rx_0_2    cone_0_2_2_7_3  0.793353340291236
    rx_0_2    cone_0_2_2_7_4  0.6087614290087191
    rx_0_2    cone_0_2_2_7_5  -0.8660254037844384
    rx_0_2    cone_0_2_2_8_0  0.4999999999999998
    rx_0_2    cone_0_2_2_8_1  0.793353340291236
    rx_0_2    cone_0_2_2_8_2  0.6087614290087194
    rx_0_2    cone_0_2_2_8_3  0.3826834323650912
    rx_0_2    cone_0_2_2_8_4  0.13052619222005
    rx_0_2    cone_0_2_2_8_5  -1
    rx_0_2    cone_0_2_2_9_0  0.8660254037844384
    rx_0_2    cone_0_2_2_9_1  0.3826834323650911
    rx_0_2    cone_0_2_2_9_2  0.13052619222005146
    rx_0_2    cone_0_2_2_9_3  -0.13052619222005224
    rx_0_2    cone_0_2_2_9_4  -0.38268343236508773
    rx_0_2    cone_0_2_2_9_5  -0.8660254037844389
    rx_0_2    cone_0_2_2_10_0  1
    rx_0_2    cone_0_2_2_10_1  -0.13052619222005038
    rx_0_2    cone_0_2_2_10_2  -0.3826834323650908
    rx_0_2    cone_0_2_2_10_3  -0.6087614290087194
    rx_0_2    cone_0_2_2_10_4  -0.7933533402912352
    rx_0_2    cone_0_2_2_10_5  -0.5000000000000006
    rx_0_2    cone_0_2_2_11_0  0.8660254037844389
    rx_0_2    cone_0_2_2_11_1  -0.6087614290087217
    rx_0_2    cone_0_2_2_11_2  -0.7933533402912338
    rx_0_2    cone_0_2_2_11_3  -0.9238795325112863
    rx_0_2    front_0_1_2_0_0  0.49999999999999994
    rx_0_2    front_0_1_2_2_0  -0.49999999999999994
    rx_0_2    front_0_1_2_3_0  -0.8660254037844387
    rx_0_2    front_0_1_2_4_0  -1
    rx_0_2    front_0_1_2_5_0  -0.8660254037844384
    rx_0_2    front_0_1_2_6_0  -0.49999999999999994
    rx_0_2    front_0_1_2_8_0  0.4999999999999998
    rx_0_2    front_0_1_2_9_0  0.8660254037844384
    rx_0_2    front_0_1_2_10_0  1
    rx_0_2    front_0_1_2_11_0  0.866025403784439
    rx_0_2    front_0_1_2_0_1  -0.9238795325112868
    rx_0_2    front_0_1_2_1_1  -0.9914448613738104
    rx_0_2    front_0_1_2_2_1  -0.7933533402912352
    rx_0_2    front_0_1_2_3_1  -0.3826834323650898
    rx_0_2    front_0_1_2_4_1  0.13052619222005135
    rx_0_2    front_0_1_2_5_1  0.6087614290087209
    rx_0_2    front_0_1_2_6_1  0.9238795325112868
    rx_0_2    front_0_1_2_7_1  0.9914448613738104
    rx_0_2    front_0_1_2_8_1  0.7933533402912356
    rx_0_2    front_0_1_2_9_1  0.38268343236509
    rx_0_2    front_0_1_2_10_1  -0.13052619222005146
    rx_0_2    front_0_1_2_11_1  -0.6087614290087199
    rx_0_2    front_0_1_2_0_2  -0.9914448613738104
    rx_0_2    front_0_1_2_1_2  -0.9238795325112868
    rx_0_2    front_0_1_2_2_2  -0.6087614290087208
    rx_0_2    front_0_1_2_3_2  -0.13052619222005138
    rx_0_2    front_0_1_2_4_2  0.38268343236508984
    rx_0_2    front_0_1_2_5_2  0.793353340291235
    rx_0_2    front_0_1_2_6_2  0.9914448613738106
    rx_0_2    front_0_1_2_7_2  0.9238795325112866
    rx_0_2    front_0_1_2_8_2  0.6087614290087209
    rx_0_2    front_0_1_2_9_2  0.13052619222005224
    rx_0_2    front_0_1_2_10_2  -0.3826834323650894
    rx_0_2    front_0_1_2_11_2  -0.7933533402912346
    rx_0_2    front_0_1_2_0_3  -0.9914448613738106
    rx_0_2    front_0_1_2_1_3  -0.7933533402912352
    rx_0_2    front_0_1_2_2_3  -0.38268343236508984
    rx_0_2    front_0_1_2_3_3  0.13052619222005124
    rx_0_2    front_0_1_2_4_3  0.6087614290087204
    rx_0_2    front_0_1_2_5_3  0.9238795325112868
    rx_0_2    front_0_1_2_6_3  0.9914448613738104
    rx_0_2    front_0_1_2_7_3  0.7933533402912356
    rx_0_2    front_0_1_2_8_3  0.3826834323650899
    rx_0_2    front_0_1_2_9_3  -0.13052619222005146
    rx_0_2    front_0_1_2_10_3  -0.6087614290087205
    rx_0_2    front_0_1_2_11_3  -0.9238795325112867
    rx_0_2    front_0_1_2_0_4  -0.9238795325112867
    rx_0_2    front_0_1_2_1_4  -0.6087614290087208
    rx_0_2    front_0_1_2_2_4  -0.13052619222005188
    rx_0_2    front_0_1_2_3_4  0.3826834323650905
    rx_0_2    front_0_1_2_4_4  0.793353340291235
    rx_0_2    front_0_1_2_5_4  0.9914448613738106
    rx_0_2    front_0_1_2_6_4  0.9238795325112867
    rx_0_2    front_0_1_2_7_4  0.6087614290087209
    rx_0_2    front_0_1_2_8_4  0.13052619222005152
    rx_0_2    front_0_1_2_9_4  -0.38268343236508884
    rx_0_2    front_0_1_2_10_4  -0.7933533402912348
    rx_0_2    front_0_1_2_11_4  -0.9914448613738103
    rx_0_2    front_0_1_2_0_5  0.49999999999999994
    rx_0_2    front_0_1_2_1_5  0.8660254037844386
    rx_0_2    front_0_1_2_2_5  1
    rx_0_2    front_0_1_2_3_5  0.8660254037844384
    rx_0_2    front_0_1_2_4_5  0.5000000000000003
    rx_0_2    front_0_1_2_6_5  -0.5000000000000001
    rx_0_2    front_0_1_2_7_5  -0.8660254037844384
    rx_0_2    front_0_1_2_8_5  -1
    rx_0_2    front_0_1_2_9_5  -0.866025403784439
    rx_0_2    front_0_1_2_10_5  -0.5000000000000004
    rx_0_2    sweep_0_1_1_xp_2  -1
    rx_0_2    sweep_0_1_1_xn_2  1
    rx_0_2    sweep_0_2_1_xp_2  -1
    rx_0_2    sweep_0_2_1_xn_2  1
    rx_0_2    sweep_0_1_2_xp_0  -1
    rx_0_2    sweep_0_1_2_xp_1  -1
    rx_0_2    sweep_0_1_2_xn_0  1
    rx_0_2    sweep_0_1_2_xn_1  1
    rx_0_2    sweep_0_2_2_xp_0  -1
    rx_0_2    sweep_0_2_2_xp_1  -1
    rx_0_2    sweep_0_2_2_xn_0  1
    rx_0_2    sweep_0_2_2_xn_1  1
    ry_0_2    dy_def_0_1  -1
    ry_0_2    dy_def_0_2  1
    ry_0_2    cone_0_1_2_0_0  0.8660254037844387
    ry_0_2    cone_0_1_2_0_1  0.38268343236508895
    ry_0_2    cone_0_1_2_0_5  -0.8660254037844387
    ry_0_2    cone_0_1_2_1_0  1
    ry_0_2    cone_0_1_2_1_5  -0.5000000000000001
    ry_0_2    cone_0_1_2_2_0  0.8660254037844387
    ry_0_2    cone_0_1_2_3_0  0.4999999999999998
    ry_0_2    cone_0_1_2_3_5  0.5000000000000003
    ry_0_2    cone_0_1_2_4_5  0.8660254037844385
    ry_0_2    cone_0_1_2_5_0  -0.5000000000000004
    ry_0_2    cone_0_1_2_5_3  -0.38268343236509106
    ry_0_2    cone_0_1_2_5_4  -0.1305261922200492
    ry_0_2    cone_0_1_2_5_5  1
    ry_0_2    cone_0_1_2_6_0  -0.8660254037844387
    ry_0_2    cone_0_1_2_6_1  -0.3826834323650905
    ry_0_2    cone_0_1_2_6_2  -0.1305261922200499
    ry_0_2    cone_0_1_2_6_3  0.13052619222005132
    ry_0_2    cone_0_1_2_6_4  0.3826834323650906
    ry_0_2    cone_0_1_2_6_5  0.8660254037844386
    ry_0_2    cone_0_1_2_7_0  -1
    ry_0_2    cone_0_1_2_7_1  0.1305261922200525
    ry_0_2    cone_0_1_2_7_2  0.3826834323650897
    ry_0_2    cone_0_1_2_7_3  0.6087614290087194
    ry_0_2    cone_0_1_2_7_4  0.7933533402912364
    ry_0_2    cone_0_1_2_7_5  0.5000000000000006
    ry_0_2    cone_0_1_2_8_0  -0.8660254037844387
    ry_0_2    cone_0_1_2_8_1  0.6087614290087197
    ry_0_2    cone_0_1_2_8_2  0.7933533402912362
    ry_0_2    cone_0_1_2_8_3  0.9238795325112862
    ry_0_2    cone_0_1_2_8_4  0.9914448613738106
    ry_0_2    cone_0_1_2_9_0  -0.5000000000000006
    ry_0_2    cone_0_1_2_9_1  0.9238795325112862
    ry_0_2    cone_0_1_2_9_2  0.9914448613738105
    ry_0_2    cone_0_1_2_9_3  0.9914448613738105
    ry_0_2    cone_0_1_2_9_4  0.9238795325112876
    ry_0_2    cone_0_1_2_9_5  -0.4999999999999994
    ry_0_2    cone_0_1_2_10_1  0.9914448613738106
    ry_0_2    cone_0_1_2_10_2  0.9238795325112864
    ry_0_2    cone_0_1_2_10_3  0.7933533402912362
    ry_0_2    cone_0_1_2_10_4  0.6087614290087204
    ry_0_2    cone_0_1_2_10_5  -0.8660254037844384
    ry_0_2    cone_0_1_2_11_0  0.4999999999999994
    ry_0_2    cone_0_1_2_11_1  0.7933533402912344
    ry_0_2    cone_0_1_2_11_2  0.6087614290087223
    ry_0_2    cone_0_1_2_11_3  0.38268343236509084
    ry_0_2    cone_0_1_2_11_5  -1
    ry_0_2    cone_0_2_2_0_0  0.8660254037844387
    ry_0_2    cone_0_2_2_0_1  0.38268343236508895
    ry_0_2    cone_0_2_2_0_5  -0.8660254037844387
    ry_0_2    cone_0_2_2_1_0  1
    ry_0_2    cone_0_2_2_1_5  -0.5000000000000001
    ry_0_2    cone_0_2_2_2_0  0.8660254037844387
    ry_0_2    cone_0_2_2_3_0  0.4999999999999998
    ry_0_2    cone_0_2_2_3_5  0.5000000000000003
    ry_0_2    cone_0_2_2_4_5  0.8660254037844385
    ry_0_2    cone_0_2_2_5_0  -0.5000000000000004
    ry_0_2    cone_0_2_2_5_3  -0.38268343236509106
    ry_0_2    cone_0_2_2_5_4  -0.1305261922200492
    ry_0_2    cone_0_2_2_5_5  1
    ry_0_2    cone_0_2_2_6_0  -0.8660254037844387
    ry_0_2    cone_0_2_2_6_1  -0.3826834323650905
    ry_0_2    cone_0_2_2_6_2  -0.1305261922200499
    ry_0_2    cone_0_2_2_6_3  0.13052619222005132
    ry_0_2    cone_0_2_2_6_4  0.3826834323650906
    ry_0_2    cone_0_2_2_6_5  0.8660254037844386
    ry_0_2    cone_0_2_2_7_0  -1
    ry_0_2    cone_0_2_2_7_1  0.1305261922200525
    ry_0_2    cone_0_2_2_7_2  0.3826834323650897
    ry_0_2    cone_0_2_2_7_3  0.6087614290087194
    ry_0_2    cone_0_2_2_7_4  0.7933533402912364
    ry_0_2    cone_0_2_2_7_5  0.5000000000000006
    ry_0_2    cone_0_2_2_8_0  -0.8660254037844387
    ry_0_2    cone_0_2_2_8_1  0.6087614290087197
    ry_0_2    cone_0_2_2_8_2  0.7933533402912362
    ry_0_2    cone_0_2_2_8_3  0.9238795325112862
    ry_0_2    cone_0_2_2_8_4  0.9914448613738106
    ry_0_2    cone_0_2_2_9_0  -0.5000000000000006
    ry_0_2    cone_0_2_2_9_1  0.9238795325112862
    ry_0_2    cone_0_2_2_9_2  0.9914448613738105
    ry_0_2    cone_0_2_2_9_3  0.9914448613738105
    ry_0_2    cone_0_2_2_9_4  0.9238795325112876
    ry_0_2    cone_0_2_2_9_5  -0.4999999999999994
    ry_0_2    cone_0_2_2_10_1  0.9914448613738106
    ry_0_2    cone_0_2_2_10_2  0.9238795325112864
    ry_0_2    cone_0_2_2_10_3  0.7933533402912362
    ry_0_2    cone_0_2_2_10_4  0.6087614290087204
    ry_0_2    cone_0_2_2_10_5  -0.8660254037844384
    ry_0_2    cone_0_2_2_11_0  0.4999999999999994
    ry_0_2    cone_0_2_2_11_1  0.7933533402912344
    ry_0_2    cone_0_2_2_11_2  0.6087614290087223
    ry_0_2    cone_0_2_2_11_3  0.38268343236509084
    ry_0_2    cone_0_2_2_11_5  -1
    ry_0_2    front_0_1_2_0_0  0.8660254037844387
    ry_0_2    front_0_1_2_1_0  1
    ry_0_2    front_0_1_2_2_0  0.8660254037844387
    ry_0_2    front_0_1_2_3_0  0.49999999999999994
    ry_0_2    front_0_1_2_5_0  -0.5000000000000002
    ry_0_2    front_0_1_2_6_0  -0.8660254037844387
    ry_0_2    front_0_1_2_7_0  -1
    ry_0_2    front_0_1_2_8_0  -0.8660254037844387
    ry_0_2    front_0_1_2_9_0  -0.5000000000000004
    ry_0_2    front_0_1_2_11_0  0.4999999999999994
    ry_0_2    front_0_1_2_0_1  0.3826834323650898
    ry_0_2    front_0_1_2_1_1  -0.13052619222005132
    ry_0_2    front_0_1_2_2_1  -0.6087614290087208
    ry_0_2    front_0_1_2_3_1  -0.9238795325112868
    ry_0_2    front_0_1_2_4_1  -0.9914448613738104
    ry_0_2    front_0_1_2_5_1  -0.7933533402912349
    ry_0_2    front_0_1_2_6_1  -0.3826834323650895
    ry_0_2    front_0_1_2_7_1  0.13052619222005124
    ry_0_2    front_0_1_2_8_1  0.6087614290087202
    ry_0_2    front_0_1_2_9_1  0.9238795325112866
    ry_0_2    front_0_1_2_10_1  0.9914448613738104
    ry_0_2    front_0_1_2_11_1  0.7933533402912357
    ry_0_2    front_0_1_2_0_2  0.13052619222005132
    ry_0_2    front_0_1_2_1_2  -0.3826834323650898
    ry_0_2    front_0_1_2_2_2  -0.7933533402912352
    ry_0_2    front_0_1_2_3_2  -0.9914448613738104
    ry_0_2    front_0_1_2_4_2  -0.9238795325112867
    ry_0_2    front_0_1_2_5_2  -0.6087614290087207
    ry_0_2    front_0_1_2_6_2  -0.13052619222005152
    ry_0_2    front_0_1_2_7_2  0.38268343236509
    ry_0_2    front_0_1_2_8_2  0.7933533402912349
    ry_0_2    front_0_1_2_9_2  0.9914448613738103
    ry_0_2    front_0_1_2_10_2  0.9238795325112868
    ry_0_2    front_0_1_2_11_2  0.6087614290087212
    ry_0_2    front_0_1_2_0_3  -0.13052619222005132
    ry_0_2    front_0_1_2_1_3  -0.6087614290087208
    ry_0_2    front_0_1_2_2_3  -0.9238795325112867
    ry_0_2    front_0_1_2_3_3  -0.9914448613738104
    ry_0_2    front_0_1_2_4_3  -0.7933533402912353
    ry_0_2    front_0_1_2_5_3  -0.3826834323650895
    ry_0_2    front_0_1_2_6_3  0.13052619222005124
    ry_0_2    front_0_1_2_7_3  0.6087614290087202
    ry_0_2    front_0_1_2_8_3  0.9238795325112867
    ry_0_2    front_0_1_2_9_3  0.9914448613738104
    ry_0_2    front_0_1_2_10_3  0.7933533402912353
    ry_0_2    front_0_1_2_11_3  0.3826834323650902
    ry_0_2    front_0_1_2_0_4  -0.38268343236508984
    ry_0_2    front_0_1_2_1_4  -0.7933533402912352
    ry_0_2    front_0_1_2_2_4  -0.9914448613738104
    ry_0_2    front_0_1_2_3_4  -0.9238795325112864
    ry_0_2    front_0_1_2_4_4  -0.6087614290087207
    ry_0_2    front_0_1_2_5_4  -0.13052619222005152
    ry_0_2    front_0_1_2_6_4  0.38268343236509017
    ry_0_2    front_0_1_2_7_4  0.7933533402912349
    ry_0_2    front_0_1_2_8_4  0.9914448613738106
    ry_0_2    front_0_1_2_9_4  0.9238795325112871
    ry_0_2    front_0_1_2_10_4  0.6087614290087211
    ry_0_2    front_0_1_2_11_4  0.13052619222005268
    ry_0_2    front_0_1_2_0_5  -0.8660254037844387
    ry_0_2    front_0_1_2_1_5  -0.5000000000000001
    ry_0_2    front_0_1_2_3_5  0.5000000000000002
    ry_0_2    front_0_1_2_4_5  0.8660254037844384
    ry_0_2    front_0_1_2_5_5  1
    ry_0_2    front_0_1_2_6_5  0.8660254037844386
    ry_0_2    front_0_1_2_7_5  0.5000000000000004
    ry_0_2    front_0_1_2_9_5  -0.4999999999999994
    ry_0_2    front_0_1_2_10_5  -0.8660254037844384
    ry_0_2    front_0_1_2_11_5  -1
    ry_0_2    sweep_0_1_1_yp_2  -1
    ry_0_2    sweep_0_1_1_yn_2  1
    ry_0_2    sweep_0_2_1_yp_2  -1
    ry_0_2    sweep_0_2_1_yn_2  1
    ry_0_2    sweep_0_1_2_yp_0  -1
    ry_0_2    sweep_0_1_2_yp_1  -1
    ry_0_2    sweep_0_1_2_yn_0  1
    ry_0_2    sweep_0_1_2_yn_1  1
    ry_0_2    sweep_0_2_2_yp_0  -1
    ry_0_2    sweep_0_2_2_yp_1  -1
    ry_0_2    sweep_0_2_2_yn_0  1
    ry_0_2    sweep_0_2_2_yn_1  1
    xi_0_2    speed_update_0_1  1
    xi_0_2    sigma_def_0_2  -4
    xi_0_2    speed_update_0_2  -1
    rx_0_3    dx_def_0_2  -1
    rx_0_3    cone_0_1_3_0_0  0.4999999999999998
    rx_0_3    cone_0_1_3_0_1  -0.9238795325112872
    rx_0_3    cone_0_1_3_0_5  0.4999999999999998
    rx_0_3    cone_0_1_3_1_5  0.8660254037844385
    rx_0_3    cone_0_1_3_2_0  -0.4999999999999999
    rx_0_3    cone_0_1_3_2_5  1
    rx_0_3    cone_0_1_3_3_0  -0.8660254037844387
    rx_0_3    cone_0_1_3_3_5  0.8660254037844385
    rx_0_3    cone_0_1_3_4_0  -1
    rx_0_3    cone_0_1_3_4_5  0.5000000000000003
    rx_0_3    cone_0_1_3_5_0  -0.8660254037844384
    rx_0_3    cone_0_1_3_5_3  0.9238795325112863
    rx_0_3    cone_0_1_3_5_4  0.9914448613738107
    rx_0_3    cone_0_1_3_6_0  -0.4999999999999998
    rx_0_3    cone_0_1_3_6_1  0.9238795325112864
    rx_0_3    cone_0_1_3_6_2  0.9914448613738106
    rx_0_3    cone_0_1_3_6_3  0.9914448613738105
    rx_0_3    cone_0_1_3_6_4  0.9238795325112864
    rx_0_3    cone_0_1_3_6_5  -0.5000000000000002
    rx_0_3    cone_0_1_3_7_1  0.9914448613738103
    rx_0_3    cone_0_1_3_7_2  0.9238795325112867
    rx_0_3    cone_0_1_3_7_3  0.793353340291236
    rx_0_3    cone_0_1_3_7_4  0.6087614290087191
    rx_0_3    cone_0_1_3_7_5  -0.8660254037844384
    rx_0_3    cone_0_1_3_8_0  0.4999999999999998
    rx_0_3    cone_0_1_3_8_1  0.793353340291236
    rx_0_3    cone_0_1_3_8_2  0.6087614290087194
    rx_0_3    cone_0_1_3_8_3  0.3826834323650912
    rx_0_3    cone_0_1_3_8_4  0.13052619222005
    rx_0_3    cone_0_1_3_8_5  -1
    rx_0_3    cone_0_1_3_9_0  0.8660254037844384
    rx_0_3    cone_0_1_3_9_1  0.3826834323650911
    rx_0_3    cone_0_1_3_9_2  0.13052619222005146
    rx_0_3    cone_0_1_3_9_3  -0.13052619222005224
    rx_0_3    cone_0_1_3_9_4  -0.38268343236508773
    rx_0_3    cone_0_1_3_9_5  -0.8660254037844389
    rx_0_3    cone_0_1_3_10_0  1
    rx_0_3    cone_0_1_3_10_1  -0.13052619222005038
    rx_0_3    cone_0_1_3_10_2  -0.3826834323650908
    rx_0_3    cone_0_1_3_10_3  -0.6087614290087194
    rx_0_3    cone_0_1_3_10_4  -0.7933533402912352
    rx_0_3    cone_0_1_3_10_5  -0.5000000000000006
    rx_0_3    cone_0_1_3_11_0  0.8660254037844389
    rx_0_3    cone_0_1_3_11_1  -0.6087614290087217
    rx_0_3    cone_0_1_3_11_2  -0.7933533402912338
    rx_0_3    cone_0_1_3_11_3  -0.9238795325112863
    rx_0_3    cone_0_2_3_0_0  0.4999999999999998
    rx_0_3    cone_0_2_3_0_1  -0.9238795325112872
    rx_0_3    cone_0_2_3_0_5  0.4999999999999998
    rx_0_3    cone_0_2_3_1_5  0.8660254037844385
    rx_0_3    cone_0_2_3_2_0  -0.4999999999999999
    rx_0_3    cone_0_2_3_2_5  1
    rx_0_3    cone_0_2_3_3_0  -0.8660254037844387
    rx_0_3    cone_0_2_3_3_5  0.8660254037844385
    rx_0_3    cone_0_2_3_4_0  -1
    rx_0_3    cone_0_2_3_4_5  0.5000000000000003
    rx_0_3    cone_0_2_3_5_0  -0.8660254037844384
    rx_0_3    cone_0_2_3_5_3  0.9238795325112863
    rx_0_3    cone_0_2_3_5_4  0.9914448613738107
    rx_0_3    cone_0_2_3_6_0  -0.4999999999999998
    rx_0_3    cone_0_2_3_6_1  0.9238795325112864
    rx_0_3    cone_0_2_3_6_2  0.9914448613738106
    rx_0_3    cone_0_2_3_6_3  0.9914448613738105
    rx_0_3    cone_0_2_3_6_4  0.9238795325112864
    rx_0_3    cone_0_2_3_6_5  -0.5000000000000002
    rx_0_3    cone_0_2_3_7_1  0.9914448613738103
    rx_0_3    cone_0_2_3_7_2  0.9238795325112867
    rx_0_3    cone_0_2_3_7_3  0.793353340291236
    rx_0_3    cone_0_2_3_7_4  0.6087614290087191
    rx_0_3    cone_0_2_3_7_5  -0.8660254037844384
    rx_0_3    cone_0_2_3_8_0  0.4999999999999998
    rx_0_3    cone_0_2_3_8_1  0.793353340291236
    rx_0_3    cone_0_2_3_8_2  0.6087614290087194
    rx_0_3    cone_0_2_3_8_3  0.3826834323650912
    rx_0_3    cone_0_2_3_8_4  0.13052619222005
    rx_0_3    cone_0_2_3_8_5  -1
    rx_0_3    cone_0_2_3_9_0  0.8660254037844384
    rx_0_3    cone_0_2_3_9_1  0.3826834323650911
    rx_0_3    cone_0_2_3_9_2  0.13052619222005146
    rx_0_3    cone_0_2_3_9_3  -0.13052619222005224
    rx_0_3    cone_0_2_3_9_4  -0.38268343236508773
    rx_0_3    cone_0_2_3_9_5  -0.8660254037844389
    rx_0_3    cone_0_2_3_10_0  1
    rx_0_3    cone_0_2_3_10_1  -0.13052619222005038
    rx_0_3    cone_0_2_3_10_2  -0.3826834323650908
    rx_0_3    cone_0_2_3_10_3  -0.6087614290087194
    rx_0_3    cone_0_2_3_10_4  -0.7933533402912352
    rx_0_3    cone_0_2_3_10_5  -0.5000000000000006
    rx_0_3    cone_0_2_3_11_0  0.8660254037844389
    rx_0_3    cone_0_2_3_11_1  -0.6087614290087217
    rx_0_3    cone_0_2_3_11_2  -0.7933533402912338
    rx_0_3    cone_0_2_3_11_3  -0.9238795325112863
    rx_0_3    front_0_1_3_0_0  0.49999999999999994
    rx_0_3    front_0_1_3_2_0  -0.49999999999999994
    rx_0_3    front_0_1_3_3_0  -0.8660254037844387
    rx_0_3    front_0_1_3_4_0  -1
    rx_0_3    front_0_1_3_5_0  -0.8660254037844384
    rx_0_3    front_0_1_3_6_0  -0.49999999999999994
    rx_0_3    front_0_1_3_8_0  0.4999999999999998
    rx_0_3    front_0_1_3_9_0  0.8660254037844384
    rx_0_3    front_0_1_3_10_0  1
    rx_0_3    front_0_1_3_11_0  0.866025403784439
    rx_0_3    front_0_1_3_0_1  -0.9238795325112868
    rx_0_3    front_0_1_3_1_1  -0.9914448613738104
    rx_0_3    front_0_1_3_2_1  -0.7933533402912352
    rx_0_3    front_0_1_3_3_1  -0.3826834323650898
    rx_0_3    front_0_1_3_4_1  0.13052619222005135
    rx_0_3    front_0_1_3_5_1  0.6087614290087209
    rx_0_3    front_0_1_3_6_1  0.9238795325112868
    rx_0_3    front_0_1_3_7_1  0.9914448613738104
    rx_0_3    front_0_1_3_8_1  0.7933533402912356
    rx_0_3    front_0_1_3_9_1  0.38268343236509
    rx_0_3    front_0_1_3_10_1  -0.13052619222005146
    rx_0_3    front_0_1_3_11_1  -0.6087614290087199
    rx_0_3    front_0_1_3_0_2  -0.9914448613738104
    rx_0_3    front_0_1_3_1_2  -0.9238795325112868
    rx_0_3    front_0_1_3_2_2  -0.6087614290087208
    rx_0_3    front_0_1_3_3_2  -0.13052619222005138
    rx_0_3    front_0_1_3_4_2  0.38268343236508984
    rx_0_3    front_0_1_3_5_2  0.793353340291235
    rx_0_3    front_0_1_3_6_2  0.9914448613738106
    rx_0_3    front_0_1_3_7_2  0.9238795325112866
    rx_0_3    front_0_1_3_8_2  0.6087614290087209
    rx_0_3    front_0_1_3_9_2  0.13052619222005224
    rx_0_3    front_0_1_3_10_2  -0.3826834323650894
    rx_0_3    front_0_1_3_11_2  -0.7933533402912346
    rx_0_3    front_0_1_3_0_3  -0.9914448613738106
    rx_0_3    front_0_1_3_1_3  -0.7933533402912352
    rx_0_3    front_0_1_3_2_3  -0.38268343236508984
    rx_0_3    front_0_1_3_3_3  0.13052619222005124
    rx_0_3    front_0_1_3_4_3  0.6087614290087204
    rx_0_3    front_0_1_3_5_3  0.9238795325112868
    rx_0_3    front_0_1_3_6_3  0.9914448613738104
    rx_0_3    front_0_1_3_7_3  0.7933533402912356
    rx_0_3    front_0_1_3_8_3  0.3826834323650899
    rx_0_3    front_0_1_3_9_3  -0.13052619222005146
    rx_0_3    front_0_1_3_10_3  -0.6087614290087205
    rx_0_3    front_0_1_3_11_3  -0.9238795325112867
    rx_0_3    front_0_1_3_0_4  -0.9238795325112867
    rx_0_3    front_0_1_3_1_4  -0.6087614290087208
    rx_0_3    front_0_1_3_2_4  -0.13052619222005188
    rx_0_3    front_0_1_3_3_4  0.3826834323650905
    rx_0_3    front_0_1_3_4_4  0.793353340291235
    rx_0_3    front_0_1_3_5_4  0.9914448613738106
    rx_0_3    front_0_1_3_6_4  0.9238795325112867
    rx_0_3    front_0_1_3_7_4  0.6087614290087209
    rx_0_3    front_0_1_3_8_4  0.13052619222005152
    rx_0_3    front_0_1_3_9_4  -0.38268343236508884
    rx_0_3    front_0_1_3_10_4  -0.7933533402912348
    rx_0_3    front_0_1_3_11_4  -0.9914448613738103
    rx_0_3    front_0_1_3_0_5  0.49999999999999994
    rx_0_3    front_0_1_3_1_5  0.8660254037844386
    rx_0_3    front_0_1_3_2_5  1
    rx_0_3    front_0_1_3_3_5  0.8660254037844384
    rx_0_3    front_0_1_3_4_5  0.5000000000000003
    rx_0_3    front_0_1_3_6_5  -0.5000000000000001
    rx_0_3    front_0_1_3_7_5  -0.8660254037844384
    rx_0_3    front_0_1_3_8_5  -1
    rx_0_3    front_0_1_3_9_5  -0.866025403784439
    rx_0_3    front_0_1_3_10_5  -0.5000000000000004
    rx_0_3    sweep_0_1_2_xp_2  -1
    rx_0_3    sweep_0_1_2_xn_2  1
    rx_0_3    sweep_0_2_2_xp_2  -1
    rx_0_3    sweep_0_2_2_xn_2  1
    ry_0_3    dy_def_0_2  -1
    ry_0_3    cone_0_1_3_0_0  0.8660254037844387
    ry_0_3    cone_0_1_3_0_1  0.38268343236508895
    ry_0_3    cone_0_1_3_0_5  -0.8660254037844387
    ry_0_3    cone_0_1_3_1_0  1
    ry_0_3    cone_0_1_3_1_5  -0.5000000000000001
    ry_0_3    cone_0_1_3_2_0  0.8660254037844387
    ry_0_3    cone_0_1_3_3_0  0.4999999999999998
    ry_0_3    cone_0_1_3_3_5  0.5000000000000003
    ry_0_3    cone_0_1_3_4_5  0.8660254037844385
    ry_0_3    cone_0_1_3_5_0  -0.5000000000000004
    ry_0_3    cone_0_1_3_5_3  -0.38268343236509106
    ry_0_3    cone_0_1_3_5_4  -0.1305261922200492
    ry_0_3    cone_0_1_3_5_5  1
    ry_0_3    cone_0_1_3_6_0  -0.8660254037844387
    ry_0_3    cone_0_1_3_6_1  -0.3826834323650905
    ry_0_3    cone_0_1_3_6_2  -0.1305261922200499
    ry_0_3    cone_0_1_3_6_3  0.13052619222005132
    ry_0_3    cone_0_1_3_6_4  0.3826834323650906
    ry_0_3    cone_0_1_3_6_5  0.8660254037844386
    ry_0_3    cone_0_1_3_7_0  -1
    ry_0_3    cone_0_1_3_7_1  0.1305261922200525
    ry_0_3    cone_0_1_3_7_2  0.3826834323650897
    ry_0_3    cone_0_1_3_7_3  0.6087614290087194
    ry_0_3    cone_0_1_3_7_4  0.7933533402912364
    ry_0_3    cone_0_1_3_7_5  0.5000000000000006
    ry_0_3    cone_0_1_3_8_0  -0.8660254037844387
    ry_0_3    cone_0_1_3_8_1  0.6087614290087197
    ry_0_3    cone_0_1_3_8_2  0.7933533402912362
    ry_0_3    cone_0_1_3_8_3  0.9238795325112862
    ry_0_3    cone_0_1_3_8_4  0.9914448613738106
    ry_0_3    cone_0_1_3_9_0  -0.5000000000000006
    ry_0_3    cone_0_1_3_9_1  0.9238795325112862
    ry_0_3    cone_0_1_3_9_2  0.9914448613738105
    ry_0_3    cone_0_1_3_9_3  0.9914448613738105
    ry_0_3    cone_0_1_3_9_4  0.9238795325112876
    ry_0_3    cone_0_1_3_9_5  -0.4999999999999994
    ry_0_3    cone_0_1_3_10_1  0.9914448613738106
    ry_0_3    cone_0_1_3_10_2  0.9238795325112864
    ry_0_3    cone_0_1_3_10_3  0.7933533402912362
    ry_0_3    cone_0_1_3_10_4  0.6087614290087204
    ry_0_3    cone_0_1_3_10_5  -0.8660254037844384
    ry_0_3    cone_0_1_3_11_0  0.4999999999999994
    ry_0_3    cone_0_1_3_11_1  0.7933533402912344
    ry_0_3    cone_0_1_3_11_2  0.6087614290087223
    ry_0_3    cone_0_1_3_11_3  0.38268343236509084
    ry_0_3    cone_0_1_3_11_5  -1
    ry_0_3    cone_0_2_3_0_0  0.8660254037844387
    ry_0_3    cone_0_2_3_0_1  0.38268343236508895
    ry_0_3    cone_0_2_3_0_5  -0.8660254037844387
    ry_0_3    cone_0_2_3_1_0  1
    ry_0_3    cone_0_2_3_1_5  -0.5000000000000001
    ry_0_3    cone_0_2_3_2_0  0.8660254037844387
    ry_0_3    cone_0_2_3_3_0  0.4999999999999998
    ry_0_3    cone_0_2_3_3_5  0.5000000000000003
    ry_0_3    cone_0_2_3_4_5  0.8660254037844385
    ry_0_3    cone_0_2_3_5_0  -0.5000000000000004
    ry_0_3    cone_0_2_3_5_3  -0.38268343236509106
    ry_0_3    cone_0_2_3_5_4  -0.1305261922200492
    ry_0_3    cone_0_2_3_5_5  1
    ry_0_3    cone_0_2_3_6_0  -0.8660254037844387
    ry_0_3    cone_0_2_3_6_1  -0.3826834323650905
    ry_0_3    cone_0_2_3_6_2  -0.1305261922200499
    ry_0_3    cone_0_2_3_6_3  0.13052619222005132
    ry_0_3    cone_0_2_3_6_4  0.3826834323650906
    ry_0_3    cone_0_2_3_6_5  0.8660254037844386
    ry_0_3    cone_0_2_3_7_0  -1
    ry_0_3    cone_0_2_3_7_1  0.1305261922200525
    ry_0_3    cone_0_2_3_7_2  0.3826834323650897
    ry_0_3    cone_0_2_3_7_3  0.6087614290087194
    ry_0_3    cone_0_2_3_7_4  0.7933533402912364
    ry_0_3    cone_0_2_3_7_5  0.5000000000000006
    ry_0_3    cone_0_2_3_8_0  -0.8660254037844387
    ry_0_3    cone_0_2_3_8_1  0.6087614290087197
    ry_0_3    cone_0_2_3_8_2  0.7933533402912362
    ry_0_3    cone_0_2_3_8_3  0.9238795325112862
    ry_0_3    cone_0_2_3_8_4  0.9914448613738106
    ry_0_3    cone_0_2_3_9_0  -0.5000000000000006
    ry_0_3    cone_0_2_3_9_1  0.9238795325112862
    ry_0_3    cone_0_2_3_9_2  0.9914448613738105
    ry_0_3    cone_0_2_3_9_3  0.9914448613738105
    ry_0_3    cone_0_2_3_9_4  0.9238795325112876
    ry_0_3    cone_0_2_3_9_5  -0.4999999999999994
    ry_0_3    cone_0_2_3_10_1  0.9914448613738106
    ry_0_3    cone_0_2_3_10_2  0.9238795325112864
    ry_0_3    cone_0_2_3_10_3  0.7933533402912362
    ry_0_3    cone_0_2_3_10_4  0.6087614290087204
    ry_0_3    cone_0_2_3_10_5  -0.8660254037844384
    ry_0_3    cone_0_2_3_11_0  0.4999999999999994
    ry_0_3    cone_0_2_3_11_1  0.7933533402912344
    ry_0_3    cone_0_2_3_11_2  0.6087614290087223
    ry_0_3    cone_0_2_3_11_3  0.38268343236509084
    ry_0_3    cone_0_2_3_11_5  -1
    ry_0_3    front_0_1_3_0_0  0.8660254037844387
    ry_0_3    front_0_1_3_1_0  1
    ry_0_3    front_0_1_3_2_0  0.8660254037844387
    ry_0_3    front_0_1_3_3_0  0.49999999999999994
    ry_0_3    front_0_1_3_5_0  -0.5000000000000002
    ry_0_3    front_0_1_3_6_0  -0.8660254037844387
    ry_0_3    front_0_1_3_7_0  -1
    ry_0_3    front_0_1_3_8_0  -0.8660254037844387
    ry_0_3    front_0_1_3_9_0  -0.5000000000000004
    ry_0_3    front_0_1_3_11_0  0.4999999999999994
    ry_0_3    front_0_1_3_0_1  0.3826834323650898
    ry_0_3    front_0_1_3_1_1  -0.13052619222005132
    ry_0_3    front_0_1_3_2_1  -0.6087614290087208
    ry_0_3    front_0_1_3_3_1  -0.9238795325112868
    ry_0_3    front_0_1_3_4_1  -0.9914448613738104
    ry_0_3    front_0_1_3_5_1  -0.7933533402912349
    ry_0_3    front_0_1_3_6_1  -0.3826834323650895
    ry_0_3    front_0_1_3_7_1  0.13052619222005124
    ry_0_3    front_0_1_3_8_1  0.6087614290087202
    ry_0_3    front_0_1_3_9_1  0.9238795325112866
    ry_0_3    front_0_1_3_10_1  0.9914448613738104
    ry_0_3    front_0_1_3_11_1  0.7933533402912357
    ry_0_3    front_0_1_3_0_2  0.13052619222005132
    ry_0_3    front_0_1_3_1_2  -0.3826834323650898
    ry_0_3    front_0_1_3_2_2  -0.7933533402912352
    ry_0_3    front_0_1_3_3_2  -0.9914448613738104
    ry_0_3    front_0_1_3_4_2  -0.9238795325112867
    ry_0_3    front_0_1_3_5_2  -0.6087614290087207
    ry_0_3    front_0_1_3_6_2  -0.13052619222005152
    ry_0_3    front_0_1_3_7_2  0.38268343236509
    ry_0_3    front_0_1_3_8_2  0.7933533402912349
    ry_0_3    front_0_1_3_9_2  0.9914448613738103
    ry_0_3    front_0_1_3_10_2  0.9238795325112868
    ry_0_3    front_0_1_3_11_2  0.6087614290087212
    ry_0_3    front_0_1_3_0_3  -0.13052619222005132
    ry_0_3    front_0_1_3_1_3  -0.6087614290087208
    ry_0_3    front_0_1_3_2_3  -0.9238795325112867
    ry_0_3    front_0_1_3_3_3  -0.9914448613738104
    ry_0_3    front_0_1_3_4_3  -0.7933533402912353
    ry_0_3    front_0_1_3_5_3  -0.3826834323650895
    ry_0_3    front_0_1_3_6_3  0.13052619222005124
    ry_0_3    front_0_1_3_7_3  0.6087614290087202
    ry_0_3    front_0_1_3_8_3  0.9238795325112867
    ry_0_3    front_0_1_3_9_3  0.9914448613738104
    ry_0_3    front_0_1_3_10_3  0.7933533402912353
    ry_0_3    front_0_1_3_11_3  0.3826834323650902
    ry_0_3    front_0_1_3_0_4  -0.38268343236508984
    ry_0_3    front_0_1_3_1_4  -0.7933533402912352
    ry_0_3    front_0_1_3_2_4  -0.9914448613738104
    ry_0_3    front_0_1_3_3_4  -0.9238795325112864
    ry_0_3    front_0_1_3_4_4  -0.6087614290087207
    ry_0_3    front_0_1_3_5_4  -0.13052619222005152
    ry_0_3    front_0_1_3_6_4  0.38268343236509017
    ry_0_3    front_0_1_3_7_4  0.7933533402912349
    ry_0_3    front_0_1_3_8_4  0.9914448613738106
    ry_0_3    front_0_1_3_9_4  0.9238795325112871
    ry_0_3    front_0_1_3_10_4  0.6087614290087211
    ry_0_3    front_0_1_3_11_4  0.13052619222005268
    ry_0_3    front_0_1_3_0_5  -0.8660254037844387
    ry_0_3    front_0_1_3_1_5  -0.5000000000000001
    ry_0_3    front_0_1_3_3_5  0.5000000000000002
    ry_0_3    front_0_1_3_4_5  0.8660254037844384
    ry_0_3    front_0_1_3_5_5  1
    ry_0_3    front_0_1_3_6_5  0.8660254037844386
    ry_0_3    front_0_1_3_7_5  0.5000000000000004
    ry_0_3    front_0_1_3_9_5  -0.4999999999999994
    ry_0_3    front_0_1_3_10_5  -0.8660254037844384
    ry_0_3    front_0_1_3_11_5  -1
    ry_0_3    sweep_0_1_2_yp_2  -1
    ry_0_3    sweep_0_1_2_yn_2  1
    ry_0_3    sweep_0_2_2_yp_2  -1
    ry_0_3    sweep_0_2_2_yn_2  1
    xi_0_3    speed_update_0_2  1
    MARKER0000  'MARKER'  'INTORG'
    bori_0_0_0  ori_onehot_0_0  1
    bori_0_0_1  ori_onehot_0_0  1
    bori_0_0_1  psi_def_0_0  -0.5235987755982988
    bori_0_0_2  ori_onehot_0_0  1
    bori_0_0_2  psi_def_0_0  -1.0471975511965976
    bori_0_0_3  ori_onehot_0_0  1
    bori_0_0_3  psi_def_0_0  -1.5707963267948966
    bori_0_0_4  ori_onehot_0_0  1
    bori_0_0_4  psi_def_0_0  -2.0943951023931953
    bori_0_0_5  ori_onehot_0_0  1
    bori_0_0_5  psi_def_0_0  -2.6179938779914944
    bori_0_0_6  ori_onehot_0_0  1
    bori_0_0_6  psi_def_0_0  -3.141592653589793
    bori_0_0_7  ori_onehot_0_0  1
    bori_0_0_7  psi_def_0_0  -3.665191429188092
    bori_0_0_8  ori_onehot_0_0  1
    bori_0_0_8  psi_def_0_0  -4.1887902047863905
    bori_0_0_9  ori_onehot_0_0  1
    bori_0_0_9  psi_def_0_0  -4.71238898038469
    bori_0_0_10  ori_onehot_0_0  1
    bori_0_0_10  psi_def_0_0  -5.235987755982989
    bori_0_0_11  ori_onehot_0_0  1
    bori_0_0_11  psi_def_0_0  -5.759586531581287
    bori_0_1_0  ori_onehot_0_1  1
    bori_0_1_0  cone_0_1_1_0_0  3.5065257242972145
    bori_0_1_0  cone_0_1_1_0_1  0.10917692427272607
    bori_0_1_0  cone_0_1_1_0_5  2.172846602469179
    bori_0_1_0  cone_0_2_1_0_0  3.5065257242972145
    bori_0_1_0  cone_0_2_1_0_1  0.10917692427272607
    bori_0_1_0  cone_0_2_1_0_5  2.172846602469179
    bori_0_1_1  ori_onehot_0_1  1
    bori_0_1_1  psi_def_0_1  -0.5235987755982988
    bori_0_1_1  cone_0_1_1_1_0  2.571
    bori_0_1_1  cone_0_1_1_1_5  2.791429534864881
    bori_0_1_1  cone_0_2_1_1_0  2.571
    bori_0_1_1  cone_0_2_1_1_5  2.791429534864881
    bori_0_1_2  ori_onehot_0_1  1
    bori_0_1_2  psi_def_0_1  -1.0471975511965976
    bori_0_1_2  cone_0_1_1_2_0  3.2115257242972155
    bori_0_1_2  cone_0_1_1_2_5  2.7209999999999996
    bori_0_1_2  cone_0_2_1_2_0  3.2115257242972155
    bori_0_1_2  cone_0_2_1_2_5  2.7209999999999996
    bori_0_1_3  ori_onehot_0_1  1
    bori_0_1_3  psi_def_0_1  -1.5707963267948966
    bori_0_1_3  cone_0_1_1_3_0  3.0504745466320617
    bori_0_1_3  cone_0_1_1_3_5  3.561429534864881
    bori_0_1_3  cone_0_2_1_3_0  3.0504745466320617
    bori_0_1_3  cone_0_2_1_3_5  3.561429534864881
    bori_0_1_4  ori_onehot_0_1  1
    bori_0_1_4  psi_def_0_1  -2.0943951023931953
    bori_0_1_4  cone_0_1_1_4_0  2.1310000000000007
    bori_0_1_4  cone_0_1_1_4_5  3.506525724297215
    bori_0_1_4  cone_0_2_1_4_0  2.1310000000000007
    bori_0_1_4  cone_0_2_1_4_5  3.506525724297215
    bori_0_1_5  ori_onehot_0_1  1
    bori_0_1_5  psi_def_0_1  -2.6179938779914944
    bori_0_1_5  cone_0_1_1_5_0  2.280474546632062
    bori_0_1_5  cone_0_1_1_5_3  0.06493336261214644
    bori_0_1_5  cone_0_1_1_5_4  0.029414728339691276
    bori_0_1_5  cone_0_1_1_5_5  2.571
    bori_0_1_5  cone_0_2_1_5_0  2.280474546632062
    bori_0_1_5  cone_0_2_1_5_3  0.06493336261214644
    bori_0_1_5  cone_0_2_1_5_4  0.029414728339691276
    bori_0_1_5  cone_0_2_1_5_5  2.571
    bori_0_1_6  ori_onehot_0_1  1
    bori_0_1_6  psi_def_0_1  -3.141592653589793
    bori_0_1_6  cone_0_1_1_6_0  1.87784660246918
    bori_0_1_6  cone_0_1_1_6_1  0.06493336261214688
    bori_0_1_6  cone_0_1_1_6_2  0.029414728339691276
    bori_0_1_6  cone_0_1_1_6_3  0.23042506435857169
    bori_0_1_6  cone_0_1_1_6_4  0.6542658484543877
    bori_0_1_6  cone_0_1_1_6_5  3.2115257242972155
    bori_0_1_6  cone_0_2_1_6_0  1.87784660246918
    bori_0_1_6  cone_0_2_1_6_1  0.06493336261214688
    bori_0_1_6  cone_0_2_1_6_2  0.029414728339691276
    bori_0_1_6  cone_0_2_1_6_3  0.23042506435857169
    bori_0_1_6  cone_0_2_1_6_4  0.6542658484543877
    bori_0_1_6  cone_0_2_1_6_5  3.2115257242972155
    bori_0_1_7  ori_onehot_0_1  1
    bori_0_1_7  psi_def_0_1  -3.665191429188092
    bori_0_1_7  cone_0_1_1_7_0  1.031
    bori_0_1_7  cone_0_1_1_7_1  0.2304250643585739
    bori_0_1_7  cone_0_1_1_7_2  0.6542658484543851
    bori_0_1_7  cone_0_1_1_7_3  0.8593292118212124
    bori_0_1_7  cone_0_1_1_7_4  0.8316404251288336
    bori_0_1_7  cone_0_1_1_7_5  3.0504745466320635
    bori_0_1_7  cone_0_2_1_7_0  1.031
    bori_0_1_7  cone_0_2_1_7_1  0.2304250643585739
    bori_0_1_7  cone_0_2_1_7_2  0.6542658484543851
    bori_0_1_7  cone_0_2_1_7_3  0.8593292118212124
    bori_0_1_7  cone_0_2_1_7_4  0.8316404251288336
    bori_0_1_7  cone_0_2_1_7_5  3.0504745466320635
    bori_0_1_8  ori_onehot_0_1  1
    bori_0_1_8  psi_def_0_1  -4.1887902047863905
    bori_0_1_8  cone_0_1_1_8_0  2.1728466024691793
    bori_0_1_8  cone_0_1_1_8_1  0.8593292118212119
    bori_0_1_8  cone_0_1_1_8_2  0.8316404251288336
    bori_0_1_8  cone_0_1_1_8_3  0.5730864334324579
    bori_0_1_8  cone_0_1_1_8_4  0.10128726398550514
    bori_0_1_8  cone_0_1_1_8_5  2.1310000000000002
    bori_0_1_8  cone_0_2_1_8_0  2.1728466024691793
    bori_0_1_8  cone_0_2_1_8_1  0.8593292118212119
    bori_0_1_8  cone_0_2_1_8_2  0.8316404251288336
    bori_0_1_8  cone_0_2_1_8_3  0.5730864334324579
    bori_0_1_8  cone_0_2_1_8_4  0.10128726398550514
    bori_0_1_8  cone_0_2_1_8_5  2.1310000000000002
    bori_0_1_9  ori_onehot_0_1  1
    bori_0_1_9  psi_def_0_1  -4.71238898038469
    bori_0_1_9  cone_0_1_1_9_0  2.7914295348648808
    bori_0_1_9  cone_0_1_1_9_1  0.5730864334324579
    bori_0_1_9  cone_0_1_1_9_2  0.1012872639855078
    bori_0_1_9  cone_0_1_1_9_3  0.02427681057567943
    bori_0_1_9  cone_0_1_1_9_4  0.3473032083370513
    bori_0_1_9  cone_0_1_1_9_5  2.280474546632063
    bori_0_1_9  cone_0_2_1_9_0  2.7914295348648808
    bori_0_1_9  cone_0_2_1_9_1  0.5730864334324579
    bori_0_1_9  cone_0_2_1_9_2  0.1012872639855078
    bori_0_1_9  cone_0_2_1_9_3  0.02427681057567943
    bori_0_1_9  cone_0_2_1_9_4  0.3473032083370513
    bori_0_1_9  cone_0_2_1_9_5  2.280474546632063
    bori_0_1_10  ori_onehot_0_1  1
    bori_0_1_10  psi_def_0_1  -5.235987755982989
    bori_0_1_10  cone_0_1_1_10_0  2.721
    bori_0_1_10  cone_0_1_1_10_1  0.024276810575675878
    bori_0_1_10  cone_0_1_1_10_2  0.3473032083370544
    bori_0_1_10  cone_0_1_1_10_3  0.47247118201369087
    bori_0_1_10  cone_0_1_1_10_4  0.39125074104938395
    bori_0_1_10  cone_0_1_1_10_5  1.877846602469181
    bori_0_1_10  cone_0_2_1_10_0  2.721
    bori_0_1_10  cone_0_2_1_10_1  0.024276810575675878
    bori_0_1_10  cone_0_2_1_10_2  0.3473032083370544
    bori_0_1_10  cone_0_2_1_10_3  0.47247118201369087
    bori_0_1_10  cone_0_2_1_10_4  0.39125074104938395
    bori_0_1_10  cone_0_2_1_10_5  1.877846602469181
    bori_0_1_11  ori_onehot_0_1  1
    bori_0_1_11  psi_def_0_1  -5.759586531581287
    bori_0_1_11  cone_0_1_1_11_0  3.56142953486488
    bori_0_1_11  cone_0_1_1_11_1  0.4724711820136904
    bori_0_1_11  cone_0_1_1_11_2  0.39125074104938573
    bori_0_1_11  cone_0_1_1_11_3  0.10917692427272785
    bori_0_1_11  cone_0_1_1_11_5  1.031
    bori_0_1_11  cone_0_2_1_11_0  3.56142953486488
    bori_0_1_11  cone_0_2_1_11_1  0.4724711820136904
    bori_0_1_11  cone_0_2_1_11_2  0.39125074104938573
    bori_0_1_11  cone_0_2_1_11_3  0.10917692427272785
    bori_0_1_11  cone_0_2_1_11_5  1.031
    bori_0_2_0  ori_onehot_0_2  1
    bori_0_2_0  cone_0_1_2_0_0  3.5065257242972145
    bori_0_2_0  cone_0_1_2_0_1  0.10917692427272607
    bori_0_2_0  cone_0_1_2_0_5  2.172846602469179
    bori_0_2_0  cone_0_2_2_0_0  3.5065257242972145
    bori_0_2_0  cone_0_2_2_0_1  0.10917692427272607
    bori_0_2_0  cone_0_2_2_0_5  2.172846602469179
    bori_0_2_1  ori_onehot_0_2  1
    bori_0_2_1  psi_def_0_2  -0.5235987755982988
    bori_0_2_1  cone_0_1_2_1_0  2.571
    bori_0_2_1  cone_0_1_2_1_5  2.791429534864881
    bori_0_2_1  cone_0_2_2_1_0  2.571
    bori_0_2_1  cone_0_2_2_1_5  2.791429534864881
    bori_0_2_2  ori_onehot_0_2  1
    bori_0_2_2  psi_def_0_2  -1.0471975511965976
    bori_0_2_2  cone_0_1_2_2_0  3.2115257242972155
    bori_0_2_2  cone_0_1_2_2_5  2.7209999999999996
    bori_0_2_2  cone_0_2_2_2_0  3.2115257242972155
    bori_0_2_2  cone_0_2_2_2_5  2.7209999999999996
    bori_0_2_3  ori_onehot_0_2  1
    bori_0_2_3  psi_def_0_2  -1.5707963267948966
    bori_0_2_3  cone_0_1_2_3_0  3.0504745466320617
    bori_0_2_3  cone_0_1_2_3_5  3.561429534864881
    bori_0_2_3  cone_0_2_2_3_0  3.0504745466320617
    bori_0_2_3  cone_0_2_2_3_5  3.561429534864881
    bori_0_2_4  ori_onehot_0_2  1
    bori_0_2_4  psi_def_0_2  -2.0943951023931953
    bori_0_2_4  cone_0_1_2_4_0  2.1310000000000007
    bori_0_2_4  cone_0_1_2_4_5  3.506525724297215
    bori_0_2_4  cone_0_2_2_4_0  2.1310000000000007
    bori_0_2_4  cone_0_2_2_4_5  3.506525724297215
    bori_0_2_5  ori_onehot_0_2  1
    bori_0_2_5  psi_def_0_2  -2.6179938779914944
    bori_0_2_5  cone_0_1_2_5_0  2.280474546632062
    bori_0_2_5  cone_0_1_2_5_3  0.06493336261214644
    bori_0_2_5  cone_0_1_2_5_4  0.029414728339691276
    bori_0_2_5  cone_0_1_2_5_5  2.571
    bori_0_2_5  cone_0_2_2_5_0  2.280474546632062
    bori_0_2_5  cone_0_2_2_5_3  0.06493336261214644
    bori_0_2_5  cone_0_2_2_5_4  0.029414728339691276
    bori_0_2_5  cone_0_2_2_5_5  2.571
    bori_0_2_6  ori_onehot_0_2  1
    bori_0_2_6  psi_def_0_2  -3.141592653589793
    bori_0_2_6  cone_0_1_2_6_0  1.87784660246918
    bori_0_2_6  cone_0_1_2_6_1  0.06493336261214688
    bori_0_2_6  cone_0_1_2_6_2  0.029414728339691276
    bori_0_2_6  cone_0_1_2_6_3  0.23042506435857169
    bori_0_2_6  cone_0_1_2_6_4  0.6542658484543877
    bori_0_2_6  cone_0_1_2_6_5  3.2115257242972155
    bori_0_2_6  cone_0_2_2_6_0  1.87784660246918
    bori_0_2_6  cone_0_2_2_6_1  0.06493336261214688
    bori_0_2_6  cone_0_2_2_6_2  0.029414728339691276
    bori_0_2_6  cone_0_2_2_6_3  0.23042506435857169
    bori_0_2_6  cone_0_2_2_6_4  0.6542658484543877
    bori_0_2_6  cone_0_2_2_6_5  3.2115257242972155
    bori_0_2_7  ori_onehot_0_2  1
    bori_0_2_7  psi_def_0_2  -3.665191429188092
    bori_0_2_7  cone_0_1_2_7_0  1.031
    bori_0_2_7  cone_0_1_2_7_1  0.2304250643585739
    bori_0_2_7  cone_0_1_2_7_2  0.6542658484543851
    bori_0_2_7  cone_0_1_2_7_3  0.8593292118212124
    bori_0_2_7  cone_0_1_2_7_4  0.8316404251288336
    bori_0_2_7  cone_0_1_2_7_5  3.0504745466320635
    bori_0_2_7  cone_0_2_2_7_0  1.031
    bori_0_2_7  cone_0_2_2_7_1  0.2304250643585739
    bori_0_2_7  cone_0_2_2_7_2  0.6542658484543851
    bori_0_2_7  cone_0_2_2_7_3  0.8593292118212124
    bori_0_2_7  cone_0_2_2_7_4  0.8316404251288336
    bori_0_2_7  cone_0_2_2_7_5  3.0504745466320635
    bori_0_2_8  ori_onehot_0_2  1
    bori_0_2_8  psi_def_0_2  -4.1887902047863905
    bori_0_2_8  cone_0_1_2_8_0  2.1728466024691793
    bori_0_2_8  cone_0_1_2_8_1  0.8593292118212119
    bori_0_2_8  cone_0_1_2_8_2  0.8316404251288336
    bori_0_2_8  cone_0_1_2_8_3  0.5730864334324579
    bori_0_2_8  cone_0_1_2_8_4  0.10128726398550514
    bori_0_2_8  cone_0_1_2_8_5  2.1310000000000002
    bori_0_2_8  cone_0_2_2_8_0  2.1728466024691793
    bori_0_2_8  cone_0_2_2_8_1  0.8593292118212119
    bori_0_2_8  cone_0_2_2_8_2  0.8316404251288336
    bori_0_2_8  cone_0_2_2_8_3  0.5730864334324579
    bori_0_2_8  cone_0_2_2_8_4  0.10128726398550514
    bori_0_2_8  cone_0_2_2_8_5  2.1310000000000002
    bori_0_2_9  ori_onehot_0_2  1
    bori_0_2_9  psi_def_0_2  -4.71238898038469
    bori_0_2_9  cone_0_1_2_9_0  2.7914295348648808
    bori_0_2_9  cone_0_1_2_9_1  0.5730864334324579
    bori_0_2_9  cone_0_1_2_9_2  0.1012872639855078
    bori_0_2_9  cone_0_1_2_9_3  0.02427681057567943
    bori_0_2_9  cone_0_1_2_9_4  0.3473032083370513
    bori_0_2_9  cone_0_1_2_9_5  2.280474546632063
    bori_0_2_9  cone_0_2_2_9_0  2.7914295348648808
    bori_0_2_9  cone_0_2_2_9_1  0.5730864334324579
    bori_0_2_9  cone_0_2_2_9_2  0.1012872639855078
    bori_0_2_9  cone_0_2_2_9_3  0.02427681057567943
    bori_0_2_9  cone_0_2_2_9_4  0.3473032083370513
    bori_0_2_9  cone_0_2_2_9_5  2.280474546632063
    bori_0_2_10  ori_onehot_0_2  1
    bori_0_2_10  psi_def_0_2  -5.235987755982989
    bori_0_2_10  cone_0_1_2_10_0  2.721
    bori_0_2_10  cone_0_1_2_10_1  0.024276810575675878
    bori_0_2_10  cone_0_1_2_10_2  0.3473032083370544
    bori_0_2_10  cone_0_1_2_10_3  0.47247118201369087
    bori_0_2_10  cone_0_1_2_10_4  0.39125074104938395
    bori_0_2_10  cone_0_1_2_10_5  1.877846602469181
    bori_0_2_10  cone_0_2_2_10_0  2.721
    bori_0_2_10  cone_0_2_2_10_1  0.024276810575675878
    bori_0_2_10  cone_0_2_2_10_2  0.3473032083370544
    bori_0_2_10  cone_0_2_2_10_3  0.47247118201369087
    bori_0_2_10  cone_0_2_2_10_4  0.39125074104938395
    bori_0_2_10  cone_0_2_2_10_5  1.877846602469181
    bori_0_2_11  ori_onehot_0_2  1
    bori_0_2_11  psi_def_0_2  -5.759586531581287
    bori_0_2_11  cone_0_1_2_11_0  3.56142953486488
    bori_0_2_11  cone_0_1_2_11_1  0.4724711820136904
    bori_0_2_11  cone_0_1_2_11_2  0.39125074104938573
    bori_0_2_11  cone_0_1_2_11_3  0.10917692427272785
    bori_0_2_11  cone_0_1_2_11_5  1.031
    bori_0_2_11  cone_0_2_2_11_0  3.56142953486488
    bori_0_2_11  cone_0_2_2_11_1  0.4724711820136904
    bori_0_2_11  cone_0_2_2_11_2  0.39125074104938573
    bori_0_2_11  cone_0_2_2_11_3  0.10917692427272785
    bori_0_2_11  cone_0_2_2_11_5  1.031
    bori_0_3_0  ori_onehot_0_3  1
    bori_0_3_0  cone_0_1_3_0_0  3.5065257242972145
    bori_0_3_0  cone_0_1_3_0_1  0.10917692427272607
    bori_0_3_0  cone_0_1_3_0_5  2.172846602469179
    bori_0_3_0  cone_0_2_3_0_0  3.5065257242972145
    bori_0_3_0  cone_0_2_3_0_1  0.10917692427272607
    bori_0_3_0  cone_0_2_3_0_5  2.172846602469179
    bori_0_3_1  ori_onehot_0_3  1
    bori_0_3_1  psi_def_0_3  -0.5235987755982988
    bori_0_3_1  cone_0_1_3_1_0  2.571
    bori_0_3_1  cone_0_1_3_1_5  2.791429534864881
    bori_0_3_1  cone_0_2_3_1_0  2.571
    bori_0_3_1  cone_0_2_3_1_5  2.791429534864881
    bori_0_3_2  ori_onehot_0_3  1
    bori_0_3_2  psi_def_0_3  -1.0471975511965976
    bori_0_3_2  cone_0_1_3_2_0  3.2115257242972155
    bori_0_3_2  cone_0_1_3_2_5  2.7209999999999996
    bori_0_3_2  cone_0_2_3_2_0  3.2115257242972155
    bori_0_3_2  cone_0_2_3_2_5  2.7209999999999996
    bori_0_3_3  ori_onehot_0_3  1
    bori_0_3_3  psi_def_0_3  -1.5707963267948966
    bori_0_3_3  cone_0_1_3_3_0  3.0504745466320617
    bori_0_3_3  cone_0_1_3_3_5  3.561429534864881
    bori_0_3_3  cone_0_2_3_3_0  3.0504745466320617
    bori_0_3_3  cone_0_2_3_3_5  3.561429534864881
    bori_0_3_4  ori_onehot_0_3  1
    bori_0_3_4  psi_def_0_3  -2.0943951023931953
    bori_0_3_4  cone_0_1_3_4_0  2.1310000000000007
    bori_0_3_4  cone_0_1_3_4_5  3.506525724297215
    bori_0_3_4  cone_0_2_3_4_0  2.1310000000000007
    bori_0_3_4  cone_0_2_3_4_5  3.506525724297215
    bori_0_3_5  ori_onehot_0_3  1
    bori_0_3_5  psi_def_0_3  -2.6179938779914944
    bori_0_3_5  cone_0_1_3_5_0  2.280474546632062
    bori_0_3_5  cone_0_1_3_5_3  0.06493336261214644
    bori_0_3_5  cone_0_1_3_5_4  0.029414728339691276
    bori_0_3_5  cone_0_1_3_5_5  2.571
    bori_0_3_5  cone_0_2_3_5_0  2.280474546632062
    bori_0_3_5  cone_0_2_3_5_3  0.06493336261214644
    bori_0_3_5  cone_0_2_3_5_4  0.029414728339691276
    bori_0_3_5  cone_0_2_3_5_5  2.571
    bori_0_3_6  ori_onehot_0_3  1
    bori_0_3_6  psi_def_0_3  -3.141592653589793
    bori_0_3_6  cone_0_1_3_6_0  1.87784660246918
    bori_0_3_6  cone_0_1_3_6_1  0.06493336261214688
    bori_0_3_6  cone_0_1_3_6_2  0.029414728339691276
    bori_0_3_6  cone_0_1_3_6_3  0.23042506435857169
    bori_0_3_6  cone_0_1_3_6_4  0.6542658484543877
    bori_0_3_6  cone_0_1_3_6_5  3.2115257242972155
    bori_0_3_6  cone_0_2_3_6_0  1.87784660246918
    bori_0_3_6  cone_0_2_3_6_1  0.06493336261214688
    bori_0_3_6  cone_0_2_3_6_2  0.029414728339691276
    bori_0_3_6  cone_0_2_3_6_3  0.23042506435857169
    bori_0_3_6  cone_0_2_3_6_4  0.6542658484543877
    bori_0_3_6  cone_0_2_3_6_5  3.2115257242972155
    bori_0_3_7  ori_onehot_0_3  1
    bori_0_3_7  psi_def_0_3  -3.665191429188092
    bori_0_3_7  cone_0_1_3_7_0  1.031
    bori_0_3_7  cone_0_1_3_7_1  0.2304250643585739
    bori_0_3_7  cone_0_1_3_7_2  0.6542658484543851
    bori_0_3_7  cone_0_1_3_7_3  0.8593292118212124
    bori_0_3_7  cone_0_1_3_7_4  0.8316404251288336
    bori_0_3_7  cone_0_1_3_7_5  3.0504745466320635
    bori_0_3_7  cone_0_2_3_7_0  1.031
    bori_0_3_7  cone_0_2_3_7_1  0.2304250643585739
    bori_0_3_7  cone_0_2_3_7_2  0.6542658484543851
    bori_0_3_7  cone_0_2_3_7_3  0.8593292118212124
    bori_0_3_7  cone_0_2_3_7_4  0.8316404251288336
    bori_0_3_7  cone_0_2_3_7_5  3.0504745466320635
    bori_0_3_8  ori_onehot_0_3  1
    bori_0_3_8  psi_def_0_3  -4.1887902047863905
    bori_0_3_8  cone_0_1_3_8_0  2.1728466024691793
    bori_0_3_8  cone_0_1_3_8_1  0.8593292118212119
    bori_0_3_8  cone_0_1_3_8_2  0.8316404251288336
    bori_0_3_8  cone_0_1_3_8_3  0.5730864334324579
    bori_0_3_8  cone_0_1_3_8_4  0.10128726398550514
    bori_0_3_8  cone_0_1_3_8_5  2.1310000000000002
    bori_0_3_8  cone_0_2_3_8_0  2.1728466024691793
    bori_0_3_8  cone_0_2_3_8_1  0.8593292118212119
    bori_0_3_8  cone_0_2_3_8_2  0.8316404251288336
    bori_0_3_8  cone_0_2_3_8_3  0.5730864334324579
    bori_0_3_8  cone_0_2_3_8_4  0.10128726398550514
    bori_0_3_8  cone_0_2_3_8_5  2.1310000000000002
    bori_0_3_9  ori_onehot_0_3  1
    bori_0_3_9  psi_def_0_3  -4.71238898038469
    bori_0_3_9  cone_0_1_3_9_0  2.7914295348648808
    bori_0_3_9  cone_0_1_3_9_1  0.5730864334324579
    bori_0_3_9  cone_0_1_3_9_2  0.1012872639855078
    bori_0_3_9  cone_0_1_3_9_3  0.02427681057567943
    bori_0_3_9  cone_0_1_3_9_4  0.3473032083370513
    bori_0_3_9  cone_0_1_3_9_5  2.280474546632063
    bori_0_3_9  cone_0_2_3_9_0  2.7914295348648808
    bori_0_3_9  cone_0_2_3_9_1  0.5730864334324579
    bori_0_3_9  cone_0_2_3_9_2  0.1012872639855078
    bori_0_3_9  cone_0_2_3_9_3  0.02427681057567943
    bori_0_3_9  cone_0_2_3_9_4  0.3473032083370513
    bori_0_3_9  cone_0_2_3_9_5  2.280474546632063
    bori_0_3_10  ori_onehot_0_3  1
    bori_0_3_10  psi_def_0_3  -5.235987755982989
    bori_0_3_10  cone_0_1_3_10_0  2.721
    bori_0_3_10  cone_0_1_3_10_1  0.024276810575675878
    bori_0_3_10  cone_0_1_3_10_2  0.3473032083370544
    bori_0_3_10  cone_0_1_3_10_3  0.47247118201369087
    bori_0_3_10  cone_0_1_3_10_4  0.39125074104938395
    bori_0_3_10  cone_0_1_3_10_5  1.877846602469181
    bori_0_3_10  cone_0_2_3_10_0  2.721
    bori_0_3_10  cone_0_2_3_10_1  0.024276810575675878
    bori_0_3_10  cone_0_2_3_10_2  0.3473032083370544
    bori_0_3_10  cone_0_2_3_10_3  0.47247118201369087
    bori_0_3_10  cone_0_2_3_10_4  0.39125074104938395
    bori_0_3_10  cone_0_2_3_10_5  1.877846602469181
    bori_0_3_11  ori_onehot_0_3  1
    bori_0_3_11  psi_def_0_3  -5.759586531581287
    bori_0_3_11  cone_0_1_3_11_0  3.56142953486488
    bori_0_3_11  cone_0_1_3_11_1  0.4724711820136904
    bori_0_3_11  cone_0_1_3_11_2  0.39125074104938573
    bori_0_3_11  cone_0_1_3_11_3  0.10917692427272785
    bori_0_3_11  cone_0_1_3_11_5  1.031
    bori_0_3_11  cone_0_2_3_11_0  3.56142953486488
    bori_0_3_11  cone_0_2_3_11_1  0.4724711820136904
    bori_0_3_11  cone_0_2_3_11_2  0.39125074104938573
    bori_0_3_11  cone_0_2_3_11_3  0.10917692427272785
    bori_0_3_11  cone_0_2_3_11_5  1.031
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
    rx_1_0    dx_def_1_0  1
    rx_1_0    cone_dt_1_2_0_6_5  -0.4687500000000001
    ry_1_0    dy_def_1_0  1
    ry_1_0    cone_dt_1_2_0_6_5  0.8118988160479111
    xi_1_0    sigma_def_1_0  -4
    xi_1_0    speed_update_1_0  -1
    rx_1_1    dx_def_1_0  -1
    rx_1_1    dx_def_1_1  1
    rx_1_1    cone_0_1_1_0_0  -0.4999999999999998
    rx_1_1    cone_0_1_1_0_1  0.9238795325112872
    rx_1_1    cone_0_1_1_0_5  -0.4999999999999998
    rx_1_1    cone_0_1_1_1_5  -0.8660254037844385
    rx_1_1    cone_0_1_1_2_0  0.4999999999999999
    rx_1_1    cone_0_1_1_2_5  -1
    rx_1_1    cone_0_1_1_3_0  0.8660254037844387
    rx_1_1    cone_0_1_1_3_5  -0.8660254037844385
    rx_1_1    cone_0_1_1_4_0  1
    rx_1_1    cone_0_1_1_4_5  -0.5000000000000003
    rx_1_1    cone_0_1_1_5_0  0.8660254037844384
    rx_1_1    cone_0_1_1_5_3  -0.9238795325112863
    rx_1_1    cone_0_1_1_5_4  -0.9914448613738107
    rx_1_1    cone_0_1_1_6_0  0.4999999999999998
    rx_1_1    cone_0_1_1_6_1  -0.9238795325112864
    rx_1_1    cone_0_1_1_6_2  -0.9914448613738106
    rx_1_1    cone_0_1_1_6_3  -0.9914448613738105
    rx_1_1    cone_0_1_1_6_4  -0.9238795325112864
    rx_1_1    cone_0_1_1_6_5  0.5000000000000002
    rx_1_1    cone_0_1_1_7_1  -0.9914448613738103
    rx_1_1    cone_0_1_1_7_2  -0.9238795325112867
    rx_1_1    cone_0_1_1_7_3  -0.793353340291236
    rx_1_1    cone_0_1_1_7_4  -0.6087614290087191
    rx_1_1    cone_0_1_1_7_5  0.8660254037844384
    rx_1_1    cone_0_1_1_8_0  -0.4999999999999998
    rx_1_1    cone_0_1_1_8_1  -0.793353340291236
    rx_1_1    cone_0_1_1_8_2  -0.6087614290087194
    rx_1_1    cone_0_1_1_8_3  -0.3826834323650912
    rx_1_1    cone_0_1_1_8_4  -0.13052619222005
    rx_1_1    cone_0_1_1_8_5  1
    rx_1_1    cone_0_1_1_9_0  -0.8660254037844384
    rx_1_1    cone_0_1_1_9_1  -0.3826834323650911
    rx_1_1    cone_0_1_1_9_2  -0.13052619222005146
    rx_1_1    cone_0_1_1_9_3  0.13052619222005224
    rx_1_1    cone_0_1_1_9_4  0.38268343236508773
    rx_1_1    cone_0_1_1_9_5  0.8660254037844389
    rx_1_1    cone_0_1_1_10_0  -1
    rx_1_1    cone_0_1_1_10_1  0.13052619222005038
    rx_1_1    cone_0_1_1_10_2  0.3826834323650908
    rx_1_1    cone_0_1_1_10_3  0.6087614290087194
    rx_1_1    cone_0_1_1_10_4  0.7933533402912352
    rx_1_1    cone_0_1_1_10_5  0.5000000000000006
    rx_1_1    cone_0_1_1_11_0  -0.8660254037844389
    rx_1_1    cone_0_1_1_11_1  0.6087614290087217
    rx_1_1    cone_0_1_1_11_2  0.7933533402912338
    rx_1_1    cone_0_1_1_11_3  0.9238795325112863
    rx_1_1    cone_1_2_1_0_0  0.4999999999999998
    rx_1_1    cone_1_2_1_0_1  -0.9238795325112872
    rx_1_1    cone_1_2_1_0_2  -0.9914448613738103
    rx_1_1    cone_1_2_1_0_3  -0.9914448613738105
    rx_1_1    cone_1_2_1_0_4  -0.9238795325112862
    rx_1_1    cone_1_2_1_0_5  0.4999999999999998
    rx_1_1    cone_1_2_1_1_1  -0.9914448613738104
    rx_1_1    cone_1_2_1_1_2  -0.9238795325112868
    rx_1_1    cone_1_2_1_1_3  -0.7933533402912355
    rx_1_1    cone_1_2_1_1_4  -0.60876142900872
    rx_1_1    cone_1_2_1_1_5  0.8660254037844385
    rx_1_1    cone_1_2_1_2_0  -0.4999999999999999
    rx_1_1    cone_1_2_1_2_1  -0.7933533402912355
    rx_1_1    cone_1_2_1_2_2  -0.6087614290087204
    rx_1_1    cone_1_2_1_2_3  -0.38268343236509
    rx_1_1    cone_1_2_1_2_4  -0.13052619222005055
    rx_1_1    cone_1_2_1_2_5  1
    rx_1_1    cone_1_2_1_3_0  -0.8660254037844387
    rx_1_1    cone_1_2_1_3_1  -0.3826834323650899
    rx_1_1    cone_1_2_1_3_2  -0.13052619222005074
    rx_1_1    cone_1_2_1_3_3  0.1305261922200512
    rx_1_1    cone_1_2_1_3_4  0.3826834323650898
    rx_1_1    cone_1_2_1_3_5  0.8660254037844385
    rx_1_1    cone_1_2_1_4_0  -1
    rx_1_1    cone_1_2_1_4_1  0.13052619222005235
    rx_1_1    cone_1_2_1_4_2  0.3826834323650897
    rx_1_1    cone_1_2_1_4_3  0.6087614290087208
    rx_1_1    cone_1_2_1_4_4  0.793353340291235
    rx_1_1    cone_1_2_1_4_5  0.5000000000000003
    rx_1_1    cone_1_2_1_5_0  -0.8660254037844384
    rx_1_1    cone_1_2_1_5_1  0.6087614290087211
    rx_1_1    cone_1_2_1_5_2  0.7933533402912353
    rx_1_1    cone_1_2_1_5_3  0.9238795325112863
    rx_1_1    cone_1_2_1_5_4  0.9914448613738107
    rx_1_1    cone_1_2_1_6_0  -0.4999999999999998
    rx_1_1    cone_1_2_1_6_1  0.9238795325112864
    rx_1_1    cone_1_2_1_6_2  0.9914448613738106
    rx_1_1    cone_1_2_1_6_3  0.9914448613738105
    rx_1_1    cone_1_2_1_6_4  0.9238795325112864
    rx_1_1    cone_1_2_1_6_5  -0.5000000000000002
    rx_1_1    cone_1_2_1_7_1  0.9914448613738103
    rx_1_1    cone_1_2_1_7_2  0.9238795325112867
    rx_1_1    cone_1_2_1_7_3  0.793353340291236
    rx_1_1    cone_1_2_1_7_4  0.6087614290087191
    rx_1_1    cone_1_2_1_7_5  -0.8660254037844384
    rx_1_1    cone_1_2_1_8_0  0.4999999999999998
    rx_1_1    cone_1_2_1_8_1  0.793353340291236
    rx_1_1    cone_1_2_1_8_2  0.6087614290087194
    rx_1_1    cone_1_2_1_8_3  0.3826834323650912
    rx_1_1    cone_1_2_1_8_4  0.13052619222005
    rx_1_1    cone_1_2_1_8_5  -1
    rx_1_1    cone_1_2_1_9_0  0.8660254037844384
    rx_1_1    cone_1_2_1_9_1  0.3826834323650911
    rx_1_1    cone_1_2_1_9_2  0.13052619222005146
    rx_1_1    cone_1_2_1_9_3  -0.13052619222005224
    rx_1_1    cone_1_2_1_9_4  -0.38268343236508773
    rx_1_1    cone_1_2_1_9_5  -0.8660254037844389
    rx_1_1    cone_1_2_1_10_0  1
    rx_1_1    cone_1_2_1_10_1  -0.13052619222005038
    rx_1_1    cone_1_2_1_10_2  -0.3826834323650908
    rx_1_1    cone_1_2_1_10_3  -0.6087614290087194
    rx_1_1    cone_1_2_1_10_4  -0.7933533402912352
    rx_1_1    cone_1_2_1_10_5  -0.5000000000000006
    rx_1_1    cone_1_2_1_11_0  0.8660254037844389
    rx_1_1    cone_1_2_1_11_1  -0.6087614290087217
    rx_1_1    cone_1_2_1_11_2  -0.7933533402912338
    rx_1_1    cone_1_2_1_11_3  -0.9238795325112863
    rx_1_1    cone_1_2_1_11_4  -0.9914448613738105
    rx_1_1    cone_dt_1_2_0_6_5  -0.03125000000000001
    rx_1_1    cone_dt_1_2_1_0_0  0.46874999999999994
    rx_1_1    cone_dt_1_2_1_0_1  -0.8661370617293315
    rx_1_1    cone_dt_1_2_1_0_2  -0.9294795575379472
    rx_1_1    cone_dt_1_2_1_0_3  -0.9294795575379474
    rx_1_1    cone_dt_1_2_1_0_4  -0.8661370617293314
    rx_1_1    cone_dt_1_2_1_0_5  0.46874999999999994
    rx_1_1    cone_dt_1_2_1_1_1  -0.9294795575379472
    rx_1_1    cone_dt_1_2_1_1_2  -0.8661370617293315
    rx_1_1    cone_dt_1_2_1_1_3  -0.743768756523033
    rx_1_1    cone_dt_1_2_1_1_4  -0.5707138396956757
    rx_1_1    cone_dt_1_2_1_1_5  0.8118988160479111
    rx_1_1    cone_dt_1_2_1_2_0  -0.46874999999999994
    rx_1_1    cone_dt_1_2_1_2_1  -0.743768756523033
    rx_1_1    cone_dt_1_2_1_2_2  -0.5707138396956757
    rx_1_1    cone_dt_1_2_1_2_3  -0.35876571784227174
    rx_1_1    cone_dt_1_2_1_2_4  -0.12236830520629864
    rx_1_1    cone_dt_1_2_1_2_5  0.9375
    rx_1_1    cone_dt_1_2_1_3_0  -0.8118988160479113
    rx_1_1    cone_dt_1_2_1_3_1  -0.3587657178422717
    rx_1_1    cone_dt_1_2_1_3_2  -0.12236830520629817
    rx_1_1    cone_dt_1_2_1_3_3  0.12236830520629804
    rx_1_1    cone_dt_1_2_1_3_4  0.35876571784227235
    rx_1_1    cone_dt_1_2_1_3_5  0.811898816047911
    rx_1_1    cone_dt_1_2_1_4_0  -0.9375
    rx_1_1    cone_dt_1_2_1_4_1  0.12236830520629814
    rx_1_1    cone_dt_1_2_1_4_2  0.35876571784227174
    rx_1_1    cone_dt_1_2_1_4_3  0.5707138396956755
    rx_1_1    cone_dt_1_2_1_4_4  0.7437687565230329
    rx_1_1    cone_dt_1_2_1_4_5  0.46875000000000033
    rx_1_1    cone_dt_1_2_1_5_0  -0.811898816047911
    rx_1_1    cone_dt_1_2_1_5_1  0.5707138396956758
    rx_1_1    cone_dt_1_2_1_5_2  0.7437687565230329
    rx_1_1    cone_dt_1_2_1_5_3  0.8661370617293315
    rx_1_1    cone_dt_1_2_1_5_4  0.9294795575379474
    rx_1_1    cone_dt_1_2_1_6_0  -0.46874999999999994
    rx_1_1    cone_dt_1_2_1_6_1  0.8661370617293315
    rx_1_1    cone_dt_1_2_1_6_2  0.9294795575379474
    rx_1_1    cone_dt_1_2_1_6_3  0.9294795575379472
    rx_1_1    cone_dt_1_2_1_6_4  0.8661370617293314
    rx_1_1    cone_dt_1_2_1_6_5  -0.4687500000000001
    rx_1_1    cone_dt_1_2_1_7_1  0.9294795575379472
    rx_1_1    cone_dt_1_2_1_7_2  0.8661370617293312
    rx_1_1    cone_dt_1_2_1_7_3  0.7437687565230334
    rx_1_1    cone_dt_1_2_1_7_4  0.5707138396956758
    rx_1_1    cone_dt_1_2_1_7_5  -0.811898816047911
    rx_1_1    cone_dt_1_2_1_8_0  0.4687499999999998
    rx_1_1    cone_dt_1_2_1_8_1  0.7437687565230334
    rx_1_1    cone_dt_1_2_1_8_2  0.5707138396956758
    rx_1_1    cone_dt_1_2_1_8_3  0.3587657178422718
    rx_1_1    cone_dt_1_2_1_8_4  0.1223683052062983
    rx_1_1    cone_dt_1_2_1_8_5  -0.9375
    rx_1_1    cone_dt_1_2_1_9_0  0.811898816047911
    rx_1_1    cone_dt_1_2_1_9_1  0.3587657178422719
    rx_1_1    cone_dt_1_2_1_9_2  0.12236830520629897
    rx_1_1    cone_dt_1_2_1_9_3  -0.12236830520629824
    rx_1_1    cone_dt_1_2_1_9_4  -0.3587657178422708
    rx_1_1    cone_dt_1_2_1_9_5  -0.8118988160479116
    rx_1_1    cone_dt_1_2_1_10_0  0.9375
    rx_1_1    cone_dt_1_2_1_10_1  -0.12236830520629824
    rx_1_1    cone_dt_1_2_1_10_2  -0.3587657178422713
    rx_1_1    cone_dt_1_2_1_10_3  -0.5707138396956755
    rx_1_1    cone_dt_1_2_1_10_4  -0.7437687565230326
    rx_1_1    cone_dt_1_2_1_10_5  -0.46875000000000044
    rx_1_1    cone_dt_1_2_1_11_0  0.8118988160479116
    rx_1_1    cone_dt_1_2_1_11_1  -0.5707138396956749
    rx_1_1    cone_dt_1_2_1_11_2  -0.7437687565230324
    rx_1_1    cone_dt_1_2_1_11_3  -0.8661370617293314
    rx_1_1    cone_dt_1_2_1_11_4  -0.9294795575379471
    rx_1_1    los_0_1_0_1_6_1  1
    rx_1_1    los_dt_0_1_0_1_6_1  0.9375
    rx_1_1    los_0_1_0_1_7_1  0.8660254037844388
    rx_1_1    los_dt_0_1_0_1_7_1  0.8118988160479114
    rx_1_1    los_0_1_0_1_8_1  0.5000000000000004
    rx_1_1    los_dt_0_1_0_1_8_1  0.46875000000000044
    rx_1_1    los_1_2_0_1_0_0  -1
    rx_1_1    los_dt_1_2_0_1_0_0  -0.9375
    rx_1_1    los_1_2_0_1_1_0  -0.8660254037844387
    rx_1_1    los_dt_1_2_0_1_1_0  -0.8118988160479113
    rx_1_1    los_1_2_0_1_2_0  -0.5000000000000001
    rx_1_1    los_dt_1_2_0_1_2_0  -0.4687500000000001
    rx_1_1    los_1_2_0_1_4_0  0.4999999999999998
    rx_1_1    los_dt_1_2_0_1_4_0  0.4687499999999998
    rx_1_1    los_1_2_0_1_5_0  0.8660254037844387
    rx_1_1    los_dt_1_2_0_1_5_0  0.8118988160479113
    rx_1_1    los_1_2_0_1_6_0  1
    rx_1_1    los_dt_1_2_0_1_6_0  0.9375
    rx_1_1    los_1_2_0_1_7_0  0.8660254037844388
    rx_1_1    los_dt_1_2_0_1_7_0  0.8118988160479114
    rx_1_1    los_1_2_0_1_8_0  0.5000000000000004
    rx_1_1    los_dt_1_2_0_1_8_0  0.46875000000000044
    rx_1_1    los_1_2_0_1_10_0  -0.5000000000000001
    rx_1_1    los_dt_1_2_0_1_10_0  -0.4687500000000001
    rx_1_1    los_1_2_0_1_11_0  -0.8660254037844384
    rx_1_1    los_dt_1_2_0_1_11_0  -0.811898816047911
    rx_1_1    los_0_1_1_1_0_1  -1
    rx_1_1    los_dt_0_1_1_1_0_1  -0.9375
    rx_1_1    los_0_1_1_1_1_1  -0.8660254037844387
    rx_1_1    los_dt_0_1_1_1_1_1  -0.8118988160479113
    rx_1_1    los_0_1_1_1_2_1  -0.5000000000000001
    rx_1_1    los_dt_0_1_1_1_2_1  -0.4687500000000001
    rx_1_1    los_0_1_1_1_4_1  0.4999999999999998
    rx_1_1    los_dt_0_1_1_1_4_1  0.4687499999999998
    rx_1_1    los_0_1_1_1_11_1  -0.8660254037844384
    rx_1_1    los_dt_0_1_1_1_11_1  -0.811898816047911
    rx_1_1    los_1_2_1_1_0_0  -1
    rx_1_1    los_dt_1_2_1_1_0_0  -0.9375
    rx_1_1    los_1_2_1_1_1_0  -0.8660254037844387
    rx_1_1    los_dt_1_2_1_1_1_0  -0.8118988160479113
    rx_1_1    los_1_2_1_1_2_0  -0.5000000000000001
    rx_1_1    los_dt_1_2_1_1_2_0  -0.4687500000000001
    rx_1_1    los_1_2_1_1_4_0  0.4999999999999998
    rx_1_1    los_dt_1_2_1_1_4_0  0.4687499999999998
    rx_1_1    los_1_2_1_1_5_0  0.8660254037844387
    rx_1_1    los_dt_1_2_1_1_5_0  0.8118988160479113
    rx_1_1    los_1_2_1_1_6_0  1
    rx_1_1    los_dt_1_2_1_1_6_0  0.9375
    rx_1_1    los_1_2_1_1_7_0  0.8660254037844388
    rx_1_1    los_dt_1_2_1_1_7_0  0.8118988160479114
    rx_1_1    los_1_2_1_1_8_0  0.5000000000000004
    rx_1_1    los_dt_1_2_1_1_8_0  0.46875000000000044
    rx_1_1    los_1_2_1_1_10_0  -0.5000000000000001
    rx_1_1    los_dt_1_2_1_1_10_0  -0.4687500000000001
    rx_1_1    los_1_2_1_1_11_0  -0.8660254037844384
    rx_1_1    los_dt_1_2_1_1_11_0  -0.811898816047911
    rx_1_1    los_0_1_2_1_0_1  -1
    rx_1_1    los_dt_0_1_2_1_0_1  -0.9375
    rx_1_1    los_0_1_2_1_1_1  -0.8660254037844387
    rx_1_1    los_dt_0_1_2_1_1_1  -0.8118988160479113
    rx_1_1    los_0_1_2_1_2_1  -0.5000000000000001
    rx_1_1    los_dt_0_1_2_1_2_1  -0.4687500000000001
    rx_1_1    los_0_1_2_1_10_1  -0.5000000000000001
    rx_1_1    los_dt_0_1_2_1_10_1  -0.4687500000000001
    rx_1_1    los_0_1_2_1_11_1  -0.8660254037844384
    rx_1_1    los_dt_0_1_2_1_11_1  -0.811898816047911
    rx_1_1    los_0_1_2_1_13_1  -0.9783497031189411
    rx_1_1    los_dt_0_1_2_1_13_1  -0.9172028466740073
    rx_1_1    los_1_2_2_1_0_0  -1
    rx_1_1    los_dt_1_2_2_1_0_0  -0.9375
    rx_1_1    los_1_2_2_1_1_0  -0.8660254037844387
    rx_1_1    los_dt_1_2_2_1_1_0  -0.8118988160479113
    rx_1_1    los_1_2_2_1_2_0  -0.5000000000000001
    rx_1_1    los_dt_1_2_2_1_2_0  -0.4687500000000001
    rx_1_1    los_1_2_2_1_5_0  0.8660254037844387
    rx_1_1    los_dt_1_2_2_1_5_0  0.8118988160479113
    rx_1_1    los_1_2_2_1_6_0  1
    rx_1_1    los_dt_1_2_2_1_6_0  0.9375
    rx_1_1    los_1_2_2_1_7_0  0.8660254037844388
    rx_1_1    los_dt_1_2_2_1_7_0  0.8118988160479114
    rx_1_1    los_1_2_2_1_8_0  0.5000000000000004
    rx_1_1    los_dt_1_2_2_1_8_0  0.46875000000000044
    rx_1_1    los_1_2_2_1_10_0  -0.5000000000000001
    rx_1_1    los_dt_1_2_2_1_10_0  -0.4687500000000001
    rx_1_1    los_1_2_2_1_11_0  -0.8660254037844384
    rx_1_1    los_dt_1_2_2_1_11_0  -0.811898816047911
    rx_1_1    los_1_2_2_1_12_0  0.1549677688452121
    rx_1_1    los_dt_1_2_2_1_12_0  0.14528228329238635
    rx_1_1    los_1_2_2_1_13_0  -0.9783497031189411
    rx_1_1    los_dt_1_2_2_1_13_0  -0.9172028466740073
    rx_1_1    los_1_2_2_1_14_0  -0.25163385176495134
    rx_1_1    los_dt_1_2_2_1_14_0  -0.23590673602964188
    rx_1_1    los_1_2_2_1_15_0  0.978549784986749
    rx_1_1    los_dt_1_2_2_1_15_0  0.9173904234250773
    rx_1_1    front_0_1_1_0_0  -0.49999999999999994
    rx_1_1    front_0_1_1_2_0  0.49999999999999994
    rx_1_1    front_0_1_1_3_0  0.8660254037844387
    rx_1_1    front_0_1_1_4_0  1
    rx_1_1    front_0_1_1_5_0  0.8660254037844384
    rx_1_1    front_0_1_1_6_0  0.49999999999999994
    rx_1_1    front_0_1_1_8_0  -0.4999999999999998
    rx_1_1    front_0_1_1_9_0  -0.8660254037844384
    rx_1_1    front_0_1_1_10_0  -1
    rx_1_1    front_0_1_1_11_0  -0.866025403784439
    rx_1_1    front_0_1_1_0_1  0.9238795325112868
    rx_1_1    front_0_1_1_1_1  0.9914448613738104
    rx_1_1    front_0_1_1_2_1  0.7933533402912352
    rx_1_1    front_0_1_1_3_1  0.3826834323650898
    rx_1_1    front_0_1_1_4_1  -0.13052619222005135
    rx_1_1    front_0_1_1_5_1  -0.6087614290087209
    rx_1_1    front_0_1_1_6_1  -0.9238795325112868
    rx_1_1    front_0_1_1_7_1  -0.9914448613738104
    rx_1_1    front_0_1_1_8_1  -0.7933533402912356
    rx_1_1    front_0_1_1_9_1  -0.38268343236509
    rx_1_1    front_0_1_1_10_1  0.13052619222005146
    rx_1_1    front_0_1_1_11_1  0.6087614290087199
    rx_1_1    front_0_1_1_0_2  0.9914448613738104
    rx_1_1    front_0_1_1_1_2  0.9238795325112868
    rx_1_1    front_0_1_1_2_2  0.6087614290087208
    rx_1_1    front_0_1_1_3_2  0.13052619222005138
    rx_1_1    front_0_1_1_4_2  -0.38268343236508984
    rx_1_1    front_0_1_1_5_2  -0.793353340291235
    rx_1_1    front_0_1_1_6_2  -0.9914448613738106
    rx_1_1    front_0_1_1_7_2  -0.9238795325112866
    rx_1_1    front_0_1_1_8_2  -0.6087614290087209
    rx_1_1    front_0_1_1_9_2  -0.13052619222005224
    rx_1_1    front_0_1_1_10_2  0.3826834323650894
    rx_1_1    front_0_1_1_11_2  0.7933533402912346
    rx_1_1    front_0_1_1_0_3  0.9914448613738106
    rx_1_1    front_0_1_1_1_3  0.7933533402912352
    rx_1_1    front_0_1_1_2_3  0.38268343236508984
    rx_1_1    front_0_1_1_3_3  -0.13052619222005124
    rx_1_1    front_0_1_1_4_3  -0.6087614290087204
    rx_1_1    front_0_1_1_5_3  -0.9238795325112868
    rx_1_1    front_0_1_1_6_3  -0.9914448613738104
    rx_1_1    front_0_1_1_7_3  -0.7933533402912356
    rx_1_1    front_0_1_1_8_3  -0.3826834323650899
    rx_1_1    front_0_1_1_9_3  0.13052619222005146
    rx_1_1    front_0_1_1_10_3  0.6087614290087205
    rx_1_1    front_0_1_1_11_3  0.9238795325112867
    rx_1_1    front_0_1_1_0_4  0.9238795325112867
    rx_1_1    front_0_1_1_1_4  0.6087614290087208
    rx_1_1    front_0_1_1_2_4  0.13052619222005188
    rx_1_1    front_0_1_1_3_4  -0.3826834323650905
    rx_1_1    front_0_1_1_4_4  -0.793353340291235
    rx_1_1    front_0_1_1_5_4  -0.9914448613738106
    rx_1_1    front_0_1_1_6_4  -0.9238795325112867
    rx_1_1    front_0_1_1_7_4  -0.6087614290087209
    rx_1_1    front_0_1_1_8_4  -0.13052619222005152
    rx_1_1    front_0_1_1_9_4  0.38268343236508884
    rx_1_1    front_0_1_1_10_4  0.7933533402912348
    rx_1_1    front_0_1_1_11_4  0.9914448613738103
    rx_1_1    front_0_1_1_0_5  -0.49999999999999994
    rx_1_1    front_0_1_1_1_5  -0.8660254037844386
    rx_1_1    front_0_1_1_2_5  -1
    rx_1_1    front_0_1_1_3_5  -0.8660254037844384
    rx_1_1    front_0_1_1_4_5  -0.5000000000000003
    rx_1_1    front_0_1_1_6_5  0.5000000000000001
    rx_1_1    front_0_1_1_7_5  0.8660254037844384
    rx_1_1    front_0_1_1_8_5  1
    rx_1_1    front_0_1_1_9_5  0.866025403784439
    rx_1_1    front_0_1_1_10_5  0.5000000000000004
    rx_1_1    seg_1_0_0_3_1  1
    rx_1_1    seg_1_0_1_1_0  -1
    rx_1_1    seg_1_0_1_3_0  1
    rx_1_1    seg_1_1_0_1_1  -1
    rx_1_1    seg_1_1_1_1_0  -1
    rx_1_1    seg_1_1_1_3_0  1
    rx_1_1    seg_1_2_0_0_1  0.1549677688452121
    rx_1_1    seg_1_2_0_2_1  -0.9783497031189413
    rx_1_1    seg_1_2_0_3_1  -1
    rx_1_1    seg_1_2_1_0_0  0.1549677688452121
    rx_1_1    seg_1_2_1_2_0  -0.9783497031189413
    rx_1_1    seg_1_2_1_3_0  -1
    rx_1_1    seg_1_2_1_4_0  -0.25163385176495134
    rx_1_1    sweep_0_1_0_xp_2  1
    rx_1_1    sweep_1_2_0_xp_2  -1
    rx_1_1    sweep_0_1_1_xp_0  1
    rx_1_1    sweep_0_1_1_xp_1  1
    rx_1_1    sweep_0_1_1_xn_0  -1
    rx_1_1    sweep_0_1_1_xn_1  -1
    rx_1_1    sweep_1_2_1_xp_0  -1
    rx_1_1    sweep_1_2_1_xp_1  -1
    rx_1_1    sweep_1_2_1_xn_0  1
    rx_1_1    sweep_1_2_1_xn_1  1
    ry_1_1    dy_def_1_0  -1
    ry_1_1    dy_def_1_1  1
    ry_1_1    cone_0_1_1_0_0  -0.8660254037844387
    ry_1_1    cone_0_1_1_0_1  -0.38268343236508895
    ry_1_1    cone_0_1_1_0_5  0.8660254037844387
    ry_1_1    cone_0_1_1_1_0  -1
    ry_1_1    cone_0_1_1_1_5  0.5000000000000001
    ry_1_1    cone_0_1_1_2_0  -0.8660254037844387
    ry_1_1    cone_0_1_1_3_0  -0.4999999999999998
    ry_1_1    cone_0_1_1_3_5  -0.5000000000000003
    ry_1_1    cone_0_1_1_4_5  -0.8660254037844385
    ry_1_1    cone_0_1_1_5_0  0.5000000000000004
    ry_1_1    cone_0_1_1_5_3  0.38268343236509106
    ry_1_1    cone_0_1_1_5_4  0.1305261922200492
    ry_1_1    cone_0_1_1_5_5  -1
    ry_1_1    cone_0_1_1_6_0  0.8660254037844387
    ry_1_1    cone_0_1_1_6_1  0.3826834323650905
    ry_1_1    cone_0_1_1_6_2  0.1305261922200499
    ry_1_1    cone_0_1_1_6_3  -0.13052619222005132
    ry_1_1    cone_0_1_1_6_4  -0.3826834323650906
    ry_1_1    cone_0_1_1_6_5  -0.8660254037844386
    ry_1_1    cone_0_1_1_7_0  1
    ry_1_1    cone_0_1_1_7_1  -0.1305261922200525
    ry_1_1    cone_0_1_1_7_2  -0.3826834323650897
    ry_1_1    cone_0_1_1_7_3  -0.6087614290087194
    ry_1_1    cone_0_1_1_7_4  -0.7933533402912364
    ry_1_1    cone_0_1_1_7_5  -0.5000000000000006
    ry_1_1    cone_0_1_1_8_0  0.8660254037844387
    ry_1_1    cone_0_1_1_8_1  -0.6087614290087197
    ry_1_1    cone_0_1_1_8_2  -0.7933533402912362
    ry_1_1    cone_0_1_1_8_3  -0.9238795325112862
    ry_1_1    cone_0_1_1_8_4  -0.9914448613738106
    ry_1_1    cone_0_1_1_9_0  0.5000000000000006
    ry_1_1    cone_0_1_1_9_1  -0.9238795325112862
    ry_1_1    cone_0_1_1_9_2  -0.9914448613738105
    ry_1_1    cone_0_1_1_9_3  -0.9914448613738105
    ry_1_1    cone_0_1_1_9_4  -0.9238795325112876
    ry_1_1    cone_0_1_1_9_5  0.4999999999999994
    ry_1_1    cone_0_1_1_10_1  -0.9914448613738106
    ry_1_1    cone_0_1_1_10_2  -0.9238795325112864
    ry_1_1    cone_0_1_1_10_3  -0.7933533402912362
    ry_1_1    cone_0_1_1_10_4  -0.6087614290087204
    ry_1_1    cone_0_1_1_10_5  0.8660254037844384
    ry_1_1    cone_0_1_1_11_0  -0.4999999999999994
    ry_1_1    cone_0_1_1_11_1  -0.7933533402912344
    ry_1_1    cone_0_1_1_11_2  -0.6087614290087223
    ry_1_1    cone_0_1_1_11_3  -0.38268343236509084
    ry_1_1    cone_0_1_1_11_5  1
    ry_1_1    cone_1_2_1_0_0  0.8660254037844387
    ry_1_1    cone_1_2_1_0_1  0.38268343236508895
    ry_1_1    cone_1_2_1_0_2  0.13052619222005205
    ry_1_1    cone_1_2_1_0_3  -0.13052619222005113
    ry_1_1    cone_1_2_1_0_4  -0.382683432365091
    ry_1_1    cone_1_2_1_0_5  -0.8660254037844387
    ry_1_1    cone_1_2_1_1_0  1
    ry_1_1    cone_1_2_1_1_1  -0.13052619222005232
    ry_1_1    cone_1_2_1_1_2  -0.38268343236508967
    ry_1_1    cone_1_2_1_1_3  -0.6087614290087202
    ry_1_1    cone_1_2_1_1_4  -0.7933533402912356
    ry_1_1    cone_1_2_1_1_5  -0.5000000000000001
    ry_1_1    cone_1_2_1_2_0  0.8660254037844387
    ry_1_1    cone_1_2_1_2_1  -0.6087614290087201
    ry_1_1    cone_1_2_1_2_2  -0.7933533402912354
    ry_1_1    cone_1_2_1_2_3  -0.9238795325112866
    ry_1_1    cone_1_2_1_2_4  -0.9914448613738106
    ry_1_1    cone_1_2_1_3_0  0.4999999999999998
    ry_1_1    cone_1_2_1_3_1  -0.9238795325112867
    ry_1_1    cone_1_2_1_3_2  -0.9914448613738105
    ry_1_1    cone_1_2_1_3_3  -0.9914448613738105
    ry_1_1    cone_1_2_1_3_4  -0.9238795325112867
    ry_1_1    cone_1_2_1_3_5  0.5000000000000003
    ry_1_1    cone_1_2_1_4_1  -0.9914448613738104
    ry_1_1    cone_1_2_1_4_2  -0.9238795325112867
    ry_1_1    cone_1_2_1_4_3  -0.793353340291235
    ry_1_1    cone_1_2_1_4_4  -0.6087614290087209
    ry_1_1    cone_1_2_1_4_5  0.8660254037844385
    ry_1_1    cone_1_2_1_5_0  -0.5000000000000004
    ry_1_1    cone_1_2_1_5_1  -0.7933533402912348
    ry_1_1    cone_1_2_1_5_2  -0.6087614290087203
    ry_1_1    cone_1_2_1_5_3  -0.38268343236509106
    ry_1_1    cone_1_2_1_5_4  -0.1305261922200492
    ry_1_1    cone_1_2_1_5_5  1
    ry_1_1    cone_1_2_1_6_0  -0.8660254037844387
    ry_1_1    cone_1_2_1_6_1  -0.3826834323650905
    ry_1_1    cone_1_2_1_6_2  -0.1305261922200499
    ry_1_1    cone_1_2_1_6_3  0.13052619222005132
    ry_1_1    cone_1_2_1_6_4  0.3826834323650906
    ry_1_1    cone_1_2_1_6_5  0.8660254037844386
    ry_1_1    cone_1_2_1_7_0  -1
    ry_1_1    cone_1_2_1_7_1  0.1305261922200525
    ry_1_1    cone_1_2_1_7_2  0.3826834323650897
    ry_1_1    cone_1_2_1_7_3  0.6087614290087194
    ry_1_1    cone_1_2_1_7_4  0.7933533402912364
    ry_1_1    cone_1_2_1_7_5  0.5000000000000006
    ry_1_1    cone_1_2_1_8_0  -0.8660254037844387
    ry_1_1    cone_1_2_1_8_1  0.6087614290087197
    ry_1_1    cone_1_2_1_8_2  0.7933533402912362
    ry_1_1    cone_1_2_1_8_3  0.9238795325112862
    ry_1_1    cone_1_2_1_8_4  0.9914448613738106
    ry_1_1    cone_1_2_1_9_0  -0.5000000000000006
    ry_1_1    cone_1_2_1_9_1  0.9238795325112862
    ry_1_1    cone_1_2_1_9_2  0.9914448613738105
    ry_1_1    cone_1_2_1_9_3  0.9914448613738105
    ry_1_1    cone_1_2_1_9_4  0.9238795325112876
    ry_1_1    cone_1_2_1_9_5  -0.4999999999999994
    ry_1_1    cone_1_2_1_10_1  0.9914448613738106
    ry_1_1    cone_1_2_1_10_2  0.9238795325112864
    ry_1_1    cone_1_2_1_10_3  0.7933533402912362
    ry_1_1    cone_1_2_1_10_4  0.6087614290087204
    ry_1_1    cone_1_2_1_10_5  -0.8660254037844384
    ry_1_1    cone_1_2_1_11_0  0.4999999999999994
    ry_1_1    cone_1_2_1_11_1  0.7933533402912344
    ry_1_1    cone_1_2_1_11_2  0.6087614290087223
    ry_1_1    cone_1_2_1_11_3  0.38268343236509084
    ry_1_1    cone_1_2_1_11_4  0.13052619222005102
    ry_1_1    cone_1_2_1_11_5  -1
    ry_1_1    cone_dt_1_2_0_6_5  0.05412658773652741
    ry_1_1    cone_dt_1_2_1_0_0  0.8118988160479113
    ry_1_1    cone_dt_1_2_1_0_1  0.3587657178422717
    ry_1_1    cone_dt_1_2_1_0_2  0.12236830520629811
    ry_1_1    cone_dt_1_2_1_0_3  -0.12236830520629811
    ry_1_1    cone_dt_1_2_1_0_4  -0.35876571784227174
    ry_1_1    cone_dt_1_2_1_0_5  -0.8118988160479113
    ry_1_1    cone_dt_1_2_1_1_0  0.9375
    ry_1_1    cone_dt_1_2_1_1_1  -0.12236830520629811
    ry_1_1    cone_dt_1_2_1_1_2  -0.3587657178422717
    ry_1_1    cone_dt_1_2_1_1_3  -0.5707138396956757
    ry_1_1    cone_dt_1_2_1_1_4  -0.743768756523033
    ry_1_1    cone_dt_1_2_1_1_5  -0.4687500000000001
    ry_1_1    cone_dt_1_2_1_2_0  0.8118988160479113
    ry_1_1    cone_dt_1_2_1_2_1  -0.5707138396956757
    ry_1_1    cone_dt_1_2_1_2_2  -0.743768756523033
    ry_1_1    cone_dt_1_2_1_2_3  -0.8661370617293314
    ry_1_1    cone_dt_1_2_1_2_4  -0.9294795575379472
    ry_1_1    cone_dt_1_2_1_3_0  0.46874999999999994
    ry_1_1    cone_dt_1_2_1_3_1  -0.8661370617293315
    ry_1_1    cone_dt_1_2_1_3_2  -0.9294795575379472
    ry_1_1    cone_dt_1_2_1_3_3  -0.9294795575379472
    ry_1_1    cone_dt_1_2_1_3_4  -0.866137061729331
    ry_1_1    cone_dt_1_2_1_3_5  0.4687500000000002
    ry_1_1    cone_dt_1_2_1_4_1  -0.9294795575379472
    ry_1_1    cone_dt_1_2_1_4_2  -0.8661370617293314
    ry_1_1    cone_dt_1_2_1_4_3  -0.7437687565230331
    ry_1_1    cone_dt_1_2_1_4_4  -0.5707138396956756
    ry_1_1    cone_dt_1_2_1_4_5  0.811898816047911
    ry_1_1    cone_dt_1_2_1_5_0  -0.4687500000000002
    ry_1_1    cone_dt_1_2_1_5_1  -0.7437687565230328
    ry_1_1    cone_dt_1_2_1_5_2  -0.5707138396956756
    ry_1_1    cone_dt_1_2_1_5_3  -0.3587657178422714
    ry_1_1    cone_dt_1_2_1_5_4  -0.1223683052062983
    ry_1_1    cone_dt_1_2_1_5_5  0.9375
    ry_1_1    cone_dt_1_2_1_6_0  -0.8118988160479113
    ry_1_1    cone_dt_1_2_1_6_1  -0.3587657178422714
    ry_1_1    cone_dt_1_2_1_6_2  -0.1223683052062983
    ry_1_1    cone_dt_1_2_1_6_3  0.12236830520629804
    ry_1_1    cone_dt_1_2_1_6_4  0.358765717842272
    ry_1_1    cone_dt_1_2_1_6_5  0.8118988160479111
    ry_1_1    cone_dt_1_2_1_7_0  -0.9375
    ry_1_1    cone_dt_1_2_1_7_1  0.12236830520629804
    ry_1_1    cone_dt_1_2_1_7_2  0.3587657178422719
    ry_1_1    cone_dt_1_2_1_7_3  0.5707138396956752
    ry_1_1    cone_dt_1_2_1_7_4  0.7437687565230328
    ry_1_1    cone_dt_1_2_1_7_5  0.46875000000000044
    ry_1_1    cone_dt_1_2_1_8_0  -0.8118988160479113
    ry_1_1    cone_dt_1_2_1_8_1  0.5707138396956752
    ry_1_1    cone_dt_1_2_1_8_2  0.7437687565230328
    ry_1_1    cone_dt_1_2_1_8_3  0.8661370617293314
    ry_1_1    cone_dt_1_2_1_8_4  0.9294795575379474
    ry_1_1    cone_dt_1_2_1_9_0  -0.46875000000000044
    ry_1_1    cone_dt_1_2_1_9_1  0.8661370617293312
    ry_1_1    cone_dt_1_2_1_9_2  0.9294795575379471
    ry_1_1    cone_dt_1_2_1_9_3  0.9294795575379472
    ry_1_1    cone_dt_1_2_1_9_4  0.8661370617293316
    ry_1_1    cone_dt_1_2_1_9_5  -0.46874999999999944
    ry_1_1    cone_dt_1_2_1_10_1  0.9294795575379472
    ry_1_1    cone_dt_1_2_1_10_2  0.8661370617293315
    ry_1_1    cone_dt_1_2_1_10_3  0.7437687565230331
    ry_1_1    cone_dt_1_2_1_10_4  0.570713839695676
    ry_1_1    cone_dt_1_2_1_10_5  -0.811898816047911
    ry_1_1    cone_dt_1_2_1_11_0  0.46874999999999944
    ry_1_1    cone_dt_1_2_1_11_1  0.7437687565230335
    ry_1_1    cone_dt_1_2_1_11_2  0.5707138396956761
    ry_1_1    cone_dt_1_2_1_11_3  0.35876571784227207
    ry_1_1    cone_dt_1_2_1_11_4  0.12236830520629939
    ry_1_1    cone_dt_1_2_1_11_5  -0.9375
    ry_1_1    los_0_1_0_1_7_1  0.4999999999999997
    ry_1_1    los_dt_0_1_0_1_7_1  0.4687499999999997
    ry_1_1    los_0_1_0_1_8_1  0.8660254037844384
    ry_1_1    los_dt_0_1_0_1_8_1  0.811898816047911
    ry_1_1    los_1_2_0_1_1_0  -0.49999999999999994
    ry_1_1    los_dt_1_2_0_1_1_0  -0.46874999999999994
    ry_1_1    los_1_2_0_1_2_0  -0.8660254037844386
    ry_1_1    los_dt_1_2_0_1_2_0  -0.8118988160479111
    ry_1_1    los_1_2_0_1_4_0  -0.8660254037844387
    ry_1_1    los_dt_1_2_0_1_4_0  -0.8118988160479113
    ry_1_1    los_1_2_0_1_5_0  -0.49999999999999994
    ry_1_1    los_dt_1_2_0_1_5_0  -0.46874999999999994
    ry_1_1    los_1_2_0_1_7_0  0.4999999999999997
    ry_1_1    los_dt_1_2_0_1_7_0  0.4687499999999997
    ry_1_1    los_1_2_0_1_8_0  0.8660254037844384
    ry_1_1    los_dt_1_2_0_1_8_0  0.811898816047911
    ry_1_1    los_1_2_0_1_9_0  1
    ry_1_1    los_dt_1_2_0_1_9_0  0.9375
    ry_1_1    los_1_2_0_1_10_0  0.8660254037844386
    ry_1_1    los_dt_1_2_0_1_10_0  0.8118988160479111
    ry_1_1    los_1_2_0_1_11_0  0.5000000000000004
    ry_1_1    los_dt_1_2_0_1_11_0  0.46875000000000044
    ry_1_1    los_0_1_1_1_1_1  -0.49999999999999994
    ry_1_1    los_dt_0_1_1_1_1_1  -0.46874999999999994
    ry_1_1    los_0_1_1_1_2_1  -0.8660254037844386
    ry_1_1    los_dt_0_1_1_1_2_1  -0.8118988160479111
    ry_1_1    los_0_1_1_1_3_1  -1
    ry_1_1    los_dt_0_1_1_1_3_1  -0.9375
    ry_1_1    los_0_1_1_1_4_1  -0.8660254037844387
    ry_1_1    los_dt_0_1_1_1_4_1  -0.8118988160479113
    ry_1_1    los_0_1_1_1_11_1  0.5000000000000004
    ry_1_1    los_dt_0_1_1_1_11_1  0.46875000000000044
    ry_1_1    los_1_2_1_1_1_0  -0.49999999999999994
    ry_1_1    los_dt_1_2_1_1_1_0  -0.46874999999999994
    ry_1_1    los_1_2_1_1_2_0  -0.8660254037844386
    ry_1_1    los_dt_1_2_1_1_2_0  -0.8118988160479111
    ry_1_1    los_1_2_1_1_3_0  -1
    ry_1_1    los_dt_1_2_1_1_3_0  -0.9375
    ry_1_1    los_1_2_1_1_4_0  -0.8660254037844387
    ry_1_1    los_dt_1_2_1_1_4_0  -0.8118988160479113
    ry_1_1    los_1_2_1_1_5_0  -0.49999999999999994
    ry_1_1    los_dt_1_2_1_1_5_0  -0.46874999999999994
    ry_1_1    los_1_2_1_1_7_0  0.4999999999999997
    ry_1_1    los_dt_1_2_1_1_7_0  0.4687499999999997
    ry_1_1    los_1_2_1_1_8_0  0.8660254037844384
    ry_1_1    los_dt_1_2_1_1_8_0  0.811898816047911
    ry_1_1    los_1_2_1_1_9_0  1
    ry_1_1    los_dt_1_2_1_1_9_0  0.9375
    ry_1_1    los_1_2_1_1_10_0  0.8660254037844386
    ry_1_1    los_dt_1_2_1_1_10_0  0.8118988160479111
    ry_1_1    los_1_2_1_1_11_0  0.5000000000000004
    ry_1_1    los_dt_1_2_1_1_11_0  0.46875000000000044
    ry_1_1    los_0_1_2_1_1_1  -0.49999999999999994
    ry_1_1    los_dt_0_1_2_1_1_1  -0.46874999999999994
    ry_1_1    los_0_1_2_1_2_1  -0.8660254037844386
    ry_1_1    los_dt_0_1_2_1_2_1  -0.8118988160479111
    ry_1_1    los_0_1_2_1_9_1  1
    ry_1_1    los_dt_0_1_2_1_9_1  0.9375
    ry_1_1    los_0_1_2_1_10_1  0.8660254037844386
    ry_1_1    los_dt_0_1_2_1_10_1  0.8118988160479111
    ry_1_1    los_0_1_2_1_11_1  0.5000000000000004
    ry_1_1    los_dt_0_1_2_1_11_1  0.46875000000000044
    ry_1_1    los_0_1_2_1_13_1  0.20695859104439135
    ry_1_1    los_dt_0_1_2_1_13_1  0.1940236791041169
    ry_1_1    los_1_2_2_1_1_0  -0.49999999999999994
    ry_1_1    los_dt_1_2_2_1_1_0  -0.46874999999999994
    ry_1_1    los_1_2_2_1_2_0  -0.8660254037844386
    ry_1_1    los_dt_1_2_2_1_2_0  -0.8118988160479111
    ry_1_1    los_1_2_2_1_5_0  -0.49999999999999994
    ry_1_1    los_dt_1_2_2_1_5_0  -0.46874999999999994
    ry_1_1    los_1_2_2_1_7_0  0.4999999999999997
    ry_1_1    los_dt_1_2_2_1_7_0  0.4687499999999997
    ry_1_1    los_1_2_2_1_8_0  0.8660254037844384
    ry_1_1    los_dt_1_2_2_1_8_0  0.811898816047911
    ry_1_1    los_1_2_2_1_9_0  1
    ry_1_1    los_dt_1_2_2_1_9_0  0.9375
    ry_1_1    los_1_2_2_1_10_0  0.8660254037844386
    ry_1_1    los_dt_1_2_2_1_10_0  0.8118988160479111
    ry_1_1    los_1_2_2_1_11_0  0.5000000000000004
    ry_1_1    los_dt_1_2_2_1_11_0  0.46875000000000044
    ry_1_1    los_1_2_2_1_12_0  0.9879195263882262
    ry_1_1    los_dt_1_2_2_1_12_0  0.926174555988962
    ry_1_1    los_1_2_2_1_13_0  0.20695859104439135
    ry_1_1    los_dt_1_2_2_1_13_0  0.1940236791041169
    ry_1_1    los_1_2_2_1_14_0  -0.9678225067882719
    ry_1_1    los_dt_1_2_2_1_14_0  -0.9073336001140049
    ry_1_1    los_1_2_2_1_15_0  -0.2060104810498418
    ry_1_1    los_dt_1_2_2_1_15_0  -0.19313482598422668
    ry_1_1    front_0_1_1_0_0  -0.8660254037844387
    ry_1_1    front_0_1_1_1_0  -1
    ry_1_1    front_0_1_1_2_0  -0.8660254037844387
    ry_1_1    front_0_1_1_3_0  -0.49999999999999994
    ry_1_1    front_0_1_1_5_0  0.5000000000000002
    ry_1_1    front_0_1_1_6_0  0.8660254037844387
    ry_1_1    front_0_1_1_7_0  1
    ry_1_1    front_0_1_1_8_0  0.8660254037844387
    ry_1_1    front_0_1_1_9_0  0.5000000000000004
    ry_1_1    front_0_1_1_11_0  -0.4999999999999994
    ry_1_1    front_0_1_1_0_1  -0.3826834323650898
    ry_1_1    front_0_1_1_1_1  0.13052619222005132
    ry_1_1    front_0_1_1_2_1  0.6087614290087208
    ry_1_1    front_0_1_1_3_1  0.9238795325112868
    ry_1_1    front_0_1_1_4_1  0.9914448613738104
    ry_1_1    front_0_1_1_5_1  0.7933533402912349
    ry_1_1    front_0_1_1_6_1  0.3826834323650895
    ry_1_1    front_0_1_1_7_1  -0.13052619222005124
    ry_1_1    front_0_1_1_8_1  -0.6087614290087202
    ry_1_1    front_0_1_1_9_1  -0.9238795325112866
    ry_1_1    front_0_1_1_10_1  -0.9914448613738104
    ry_1_1    front_0_1_1_11_1  -0.7933533402912357
    ry_1_1    front_0_1_1_0_2  -0.13052619222005132
    ry_1_1    front_0_1_1_1_2  0.3826834323650898
    ry_1_1    front_0_1_1_2_2  0.7933533402912352
    ry_1_1    front_0_1_1_3_2  0.9914448613738104
    ry_1_1    front_0_1_1_4_2  0.9238795325112867
    ry_1_1    front_0_1_1_5_2  0.6087614290087207
    ry_1_1    front_0_1_1_6_2  0.13052619222005152
    ry_1_1    front_0_1_1_7_2  -0.38268343236509
    ry_1_1    front_0_1_1_8_2  -0.7933533402912349
    ry_1_1    front_0_1_1_9_2  -0.9914448613738103
    ry_1_1    front_0_1_1_10_2  -0.9238795325112868
    ry_1_1    front_0_1_1_11_2  -0.6087614290087212
    ry_1_1    front_0_1_1_0_3  0.13052619222005132
    ry_1_1    front_0_1_1_1_3  0.6087614290087208
    ry_1_1    front_0_1_1_2_3  0.9238795325112867
    ry_1_1    front_0_1_1_3_3  0.9914448613738104
    ry_1_1    front_0_1_1_4_3  0.7933533402912353
    ry_1_1    front_0_1_1_5_3  0.3826834323650895
    ry_1_1    front_0_1_1_6_3  -0.13052619222005124
    ry_1_1    front_0_1_1_7_3  -0.6087614290087202
    ry_1_1    front_0_1_1_8_3  -0.9238795325112867
    ry_1_1    front_0_1_1_9_3  -0.9914448613738104
    ry_1_1    front_0_1_1_10_3  -0.7933533402912353
    ry_1_1    front_0_1_1_11_3  -0.3826834323650902
    ry_1_1    front_0_1_1_0_4  0.38268343236508984
    ry_1_1    front_0_1_1_1_4  0.7933533402912352
    ry_1_1    front_0_1_1_2_4  0.9914448613738104
    ry_1_1    front_0_1_1_3_4  0.9238795325112864
    ry_1_1    front_0_1_1_4_4  0.6087614290087207
    ry_1_1    front_0_1_1_5_4  0.13052619222005152
    ry_1_1    front_0_1_1_6_4  -0.38268343236509017
    ry_1_1    front_0_1_1_7_4  -0.7933533402912349
    ry_1_1    front_0_1_1_8_4  -0.9914448613738106
    ry_1_1    front_0_1_1_9_4  -0.9238795325112871
    ry_1_1    front_0_1_1_10_4  -0.6087614290087211
    ry_1_1    front_0_1_1_11_4  -0.13052619222005268
    ry_1_1    front_0_1_1_0_5  0.8660254037844387
    ry_1_1    front_0_1_1_1_5  0.5000000000000001
    ry_1_1    front_0_1_1_3_5  -0.5000000000000002
    ry_1_1    front_0_1_1_4_5  -0.8660254037844384
    ry_1_1    front_0_1_1_5_5  -1
    ry_1_1    front_0_1_1_6_5  -0.8660254037844386
    ry_1_1    front_0_1_1_7_5  -0.5000000000000004
    ry_1_1    front_0_1_1_9_5  0.4999999999999994
    ry_1_1    front_0_1_1_10_5  0.8660254037844384
    ry_1_1    front_0_1_1_11_5  1
    ry_1_1    seg_1_0_0_0_1  1
    ry_1_1    seg_1_0_1_0_0  1
    ry_1_1    seg_1_1_0_2_1  -1
    ry_1_1    seg_1_1_1_0_0  1
    ry_1_1    seg_1_1_1_2_0  -1
    ry_1_1    seg_1_2_0_0_1  0.9879195263882262
    ry_1_1    seg_1_2_0_1_1  1
    ry_1_1    seg_1_2_0_2_1  0.20695859104439118
    ry_1_1    seg_1_2_1_0_0  0.9879195263882262
    ry_1_1    seg_1_2_1_1_0  1
    ry_1_1    seg_1_2_1_2_0  0.20695859104439118
    ry_1_1    seg_1_2_1_4_0  -0.9678225067882719
    ry_1_1    sweep_0_1_0_yp_2  1
    ry_1_1    sweep_0_1_1_yp_0  1
    ry_1_1    sweep_0_1_1_yp_1  1
    ry_1_1    sweep_0_1_1_yn_0  -1
    ry_1_1    sweep_0_1_1_yn_1  -1
    ry_1_1    sweep_1_2_1_yp_0  -1
    ry_1_1    sweep_1_2_1_yp_1  -1
    ry_1_1    sweep_1_2_1_yn_0  1
    ry_1_1    sweep_1_2_1_yn_1  1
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
    rx_1_2    cone_0_1_2_0_1  0.9238795325112872
    rx_1_2    cone_0_1_2_0_5  -0.4999999999999998
    rx_1_2    cone_0_1_2_1_5  -0.8660254037844385
    rx_1_2    cone_0_1_2_2_0  0.4999999999999999
    rx_1_2    cone_0_1_2_2_5  -1
    rx_1_2    cone_0_1_2_3_0  0.8660254037844387
    rx_1_2    cone_0_1_2_3_5  -0.8660254037844385
    rx_1_2    cone_0_1_2_4_0  1
    rx_1_2    cone_0_1_2_4_5  -0.5000000000000003
    rx_1_2    cone_0_1_2_5_0  0.8660254037844384
    rx_1_2    cone_0_1_2_5_3  -0.9238795325112863
    rx_1_2    cone_0_1_2_5_4  -0.9914448613738107
    rx_1_2    cone_0_1_2_6_0  0.4999999999999998
    rx_1_2    cone_0_1_2_6_1  -0.9238795325112864
    rx_1_2    cone_0_1_2_6_2  -0.9914448613738106
    rx_1_2    cone_0_1_2_6_3  -0.9914448613738105
    rx_1_2    cone_0_1_2_6_4  -0.9238795325112864
    rx_1_2    cone_0_1_2_6_5  0.5000000000000002
    rx_1_2    cone_0_1_2_7_1  -0.9914448613738103
    rx_1_2    cone_0_1_2_7_2  -0.9238795325112867
    rx_1_2    cone_0_1_2_7_3  -0.793353340291236
    rx_1_2    cone_0_1_2_7_4  -0.6087614290087191
    rx_1_2    cone_0_1_2_7_5  0.8660254037844384
    rx_1_2    cone_0_1_2_8_0  -0.4999999999999998
    rx_1_2    cone_0_1_2_8_1  -0.793353340291236
    rx_1_2    cone_0_1_2_8_2  -0.6087614290087194
    rx_1_2    cone_0_1_2_8_3  -0.3826834323650912
    rx_1_2    cone_0_1_2_8_4  -0.13052619222005
    rx_1_2    cone_0_1_2_8_5  1
    rx_1_2    cone_0_1_2_9_0  -0.8660254037844384
    rx_1_2    cone_0_1_2_9_1  -0.3826834323650911
    rx_1_2    cone_0_1_2_9_2  -0.13052619222005146
    rx_1_2    cone_0_1_2_9_3  0.13052619222005224
    rx_1_2    cone_0_1_2_9_4  0.38268343236508773
    rx_1_2    cone_0_1_2_9_5  0.8660254037844389
    rx_1_2    cone_0_1_2_10_0  -1
    rx_1_2    cone_0_1_2_10_1  0.13052619222005038
    rx_1_2    cone_0_1_2_10_2  0.3826834323650908
    rx_1_2    cone_0_1_2_10_3  0.6087614290087194
    rx_1_2    cone_0_1_2_10_4  0.7933533402912352
    rx_1_2    cone_0_1_2_10_5  0.5000000000000006
    rx_1_2    cone_0_1_2_11_0  -0.8660254037844389
    rx_1_2    cone_0_1_2_11_1  0.6087614290087217
    rx_1_2    cone_0_1_2_11_2  0.7933533402912338
    rx_1_2    cone_0_1_2_11_3  0.9238795325112863
    rx_1_2    cone_1_2_2_0_0  0.4999999999999998
    rx_1_2    cone_1_2_2_0_1  -0.9238795325112872
    rx_1_2    cone_1_2_2_0_2  -0.9914448613738103
    rx_1_2    cone_1_2_2_0_3  -0.9914448613738105
    rx_1_2    cone_1_2_2_0_4  -0.9238795325112862
    rx_1_2    cone_1_2_2_0_5  0.4999999999999998
    rx_1_2    cone_1_2_2_1_1  -0.9914448613738104
    rx_1_2    cone_1_2_2_1_2  -0.9238795325112868
    rx_1_2    cone_1_2_2_1_3  -0.7933533402912355
    rx_1_2    cone_1_2_2_1_4  -0.60876142900872
    rx_1_2    cone_1_2_2_1_5  0.8660254037844385
    rx_1_2    cone_1_2_2_2_0  -0.4999999999999999
    rx_1_2    cone_1_2_2_2_1  -0.7933533402912355
    rx_1_2    cone_1_2_2_2_2  -0.6087614290087204
    rx_1_2    cone_1_2_2_2_3  -0.38268343236509
    rx_1_2    cone_1_2_2_2_4  -0.13052619222005055
    rx_1_2    cone_1_2_2_2_5  1
    rx_1_2    cone_1_2_2_3_0  -0.8660254037844387
    rx_1_2    cone_1_2_2_3_1  -0.3826834323650899
    rx_1_2    cone_1_2_2_3_2  -0.13052619222005074
    rx_1_2    cone_1_2_2_3_3  0.1305261922200512
    rx_1_2    cone_1_2_2_3_4  0.3826834323650898
    rx_1_2    cone_1_2_2_3_5  0.8660254037844385
    rx_1_2    cone_1_2_2_4_0  -1
    rx_1_2    cone_1_2_2_4_1  0.13052619222005235
    rx_1_2    cone_1_2_2_4_2  0.3826834323650897
    rx_1_2    cone_1_2_2_4_3  0.6087614290087208
    rx_1_2    cone_1_2_2_4_4  0.793353340291235
    rx_1_2    cone_1_2_2_4_5  0.5000000000000003
    rx_1_2    cone_1_2_2_5_0  -0.8660254037844384
    rx_1_2    cone_1_2_2_5_1  0.6087614290087211
    rx_1_2    cone_1_2_2_5_2  0.7933533402912353
    rx_1_2    cone_1_2_2_5_3  0.9238795325112863
    rx_1_2    cone_1_2_2_5_4  0.9914448613738107
    rx_1_2    cone_1_2_2_6_0  -0.4999999999999998
    rx_1_2    cone_1_2_2_6_1  0.9238795325112864
    rx_1_2    cone_1_2_2_6_2  0.9914448613738106
    rx_1_2    cone_1_2_2_6_3  0.9914448613738105
    rx_1_2    cone_1_2_2_6_4  0.9238795325112864
    rx_1_2    cone_1_2_2_6_5  -0.5000000000000002
    rx_1_2    cone_1_2_2_7_1  0.9914448613738103
    rx_1_2    cone_1_2_2_7_2  0.9238795325112867
    rx_1_2    cone_1_2_2_7_3  0.793353340291236
    rx_1_2    cone_1_2_2_7_4  0.6087614290087191
    rx_1_2    cone_1_2_2_7_5  -0.8660254037844384
    rx_1_2    cone_1_2_2_8_0  0.4999999999999998
    rx_1_2    cone_1_2_2_8_1  0.793353340291236
    rx_1_2    cone_1_2_2_8_2  0.6087614290087194
    rx_1_2    cone_1_2_2_8_3  0.3826834323650912
    rx_1_2    cone_1_2_2_8_4  0.13052619222005
    rx_1_2    cone_1_2_2_8_5  -1
    rx_1_2    cone_1_2_2_9_0  0.8660254037844384
    rx_1_2    cone_1_2_2_9_1  0.3826834323650911
    rx_1_2    cone_1_2_2_9_2  0.13052619222005146
    rx_1_2    cone_1_2_2_9_3  -0.13052619222005224
    rx_1_2    cone_1_2_2_9_4  -0.38268343236508773
    rx_1_2    cone_1_2_2_9_5  -0.8660254037844389
    rx_1_2    cone_1_2_2_10_0  1
    rx_1_2    cone_1_2_2_10_1  -0.13052619222005038
    rx_1_2    cone_1_2_2_10_2  -0.3826834323650908
    rx_1_2    cone_1_2_2_10_3  -0.6087614290087194
    rx_1_2    cone_1_2_2_10_4  -0.7933533402912352
    rx_1_2    cone_1_2_2_10_5  -0.5000000000000006
    rx_1_2    cone_1_2_2_11_0  0.8660254037844389
    rx_1_2    cone_1_2_2_11_1  -0.6087614290087217
    rx_1_2    cone_1_2_2_11_2  -0.7933533402912338
    rx_1_2    cone_1_2_2_11_3  -0.9238795325112863
    rx_1_2    cone_1_2_2_11_4  -0.9914448613738105
    rx_1_2    cone_dt_1_2_1_0_0  0.031249999999999997
    rx_1_2    cone_dt_1_2_1_0_1  -0.05774247078195543
    rx_1_2    cone_dt_1_2_1_0_2  -0.06196530383586315
    rx_1_2    cone_dt_1_2_1_0_3  -0.06196530383586316
    rx_1_2    cone_dt_1_2_1_0_4  -0.05774247078195542
    rx_1_2    cone_dt_1_2_1_0_5  0.031249999999999997
    rx_1_2    cone_dt_1_2_1_1_1  -0.06196530383586315
    rx_1_2    cone_dt_1_2_1_1_2  -0.05774247078195543
    rx_1_2    cone_dt_1_2_1_1_3  -0.0495845837682022
    rx_1_2    cone_dt_1_2_1_1_4  -0.03804758931304505
    rx_1_2    cone_dt_1_2_1_1_5  0.05412658773652741
    rx_1_2    cone_dt_1_2_1_2_0  -0.031249999999999997
    rx_1_2    cone_dt_1_2_1_2_1  -0.0495845837682022
    rx_1_2    cone_dt_1_2_1_2_2  -0.03804758931304505
    rx_1_2    cone_dt_1_2_1_2_3  -0.023917714522818115
    rx_1_2    cone_dt_1_2_1_2_4  -0.008157887013753242
    rx_1_2    cone_dt_1_2_1_2_5  0.0625
    rx_1_2    cone_dt_1_2_1_3_0  -0.05412658773652742
    rx_1_2    cone_dt_1_2_1_3_1  -0.02391771452281811
    rx_1_2    cone_dt_1_2_1_3_2  -0.008157887013753211
    rx_1_2    cone_dt_1_2_1_3_3  0.008157887013753203
    rx_1_2    cone_dt_1_2_1_3_4  0.023917714522818156
    rx_1_2    cone_dt_1_2_1_3_5  0.0541265877365274
    rx_1_2    cone_dt_1_2_1_4_0  -0.0625
    rx_1_2    cone_dt_1_2_1_4_1  0.00815788701375321
    rx_1_2    cone_dt_1_2_1_4_2  0.023917714522818115
    rx_1_2    cone_dt_1_2_1_4_3  0.03804758931304503
    rx_1_2    cone_dt_1_2_1_4_4  0.04958458376820219
    rx_1_2    cone_dt_1_2_1_4_5  0.03125000000000002
    rx_1_2    cone_dt_1_2_1_5_0  -0.0541265877365274
    rx_1_2    cone_dt_1_2_1_5_1  0.038047589313045055
    rx_1_2    cone_dt_1_2_1_5_2  0.04958458376820219
    rx_1_2    cone_dt_1_2_1_5_3  0.05774247078195543
    rx_1_2    cone_dt_1_2_1_5_4  0.06196530383586316
    rx_1_2    cone_dt_1_2_1_6_0  -0.031249999999999997
    rx_1_2    cone_dt_1_2_1_6_1  0.05774247078195543
    rx_1_2    cone_dt_1_2_1_6_2  0.06196530383586316
    rx_1_2    cone_dt_1_2_1_6_3  0.06196530383586315
    rx_1_2    cone_dt_1_2_1_6_4  0.05774247078195542
    rx_1_2    cone_dt_1_2_1_6_5  -0.03125000000000001
    rx_1_2    cone_dt_1_2_1_7_1  0.06196530383586315
    rx_1_2    cone_dt_1_2_1_7_2  0.057742470781955414
    rx_1_2    cone_dt_1_2_1_7_3  0.049584583768202226
    rx_1_2    cone_dt_1_2_1_7_4  0.038047589313045055
    rx_1_2    cone_dt_1_2_1_7_5  -0.0541265877365274
    rx_1_2    cone_dt_1_2_1_8_0  0.031249999999999986
    rx_1_2    cone_dt_1_2_1_8_1  0.049584583768202226
    rx_1_2    cone_dt_1_2_1_8_2  0.038047589313045055
    rx_1_2    cone_dt_1_2_1_8_3  0.02391771452281812
    rx_1_2    cone_dt_1_2_1_8_4  0.00815788701375322
    rx_1_2    cone_dt_1_2_1_8_5  -0.0625
    rx_1_2    cone_dt_1_2_1_9_0  0.0541265877365274
    rx_1_2    cone_dt_1_2_1_9_1  0.023917714522818125
    rx_1_2    cone_dt_1_2_1_9_2  0.008157887013753265
    rx_1_2    cone_dt_1_2_1_9_3  -0.008157887013753216
    rx_1_2    cone_dt_1_2_1_9_4  -0.023917714522818052
    rx_1_2    cone_dt_1_2_1_9_5  -0.05412658773652744
    rx_1_2    cone_dt_1_2_1_10_0  0.0625
    rx_1_2    cone_dt_1_2_1_10_1  -0.008157887013753216
    rx_1_2    cone_dt_1_2_1_10_2  -0.023917714522818087
    rx_1_2    cone_dt_1_2_1_10_3  -0.038047589313045034
    rx_1_2    cone_dt_1_2_1_10_4  -0.04958458376820218
    rx_1_2    cone_dt_1_2_1_10_5  -0.03125000000000003
    rx_1_2    cone_dt_1_2_1_11_0  0.05412658773652744
    rx_1_2    cone_dt_1_2_1_11_1  -0.03804758931304499
    rx_1_2    cone_dt_1_2_1_11_2  -0.04958458376820216
    rx_1_2    cone_dt_1_2_1_11_3  -0.05774247078195542
    rx_1_2    cone_dt_1_2_1_11_4  -0.06196530383586314
    rx_1_2    cone_dt_1_2_2_0_0  0.46874999999999994
    rx_1_2    cone_dt_1_2_2_0_1  -0.8661370617293315
    rx_1_2    cone_dt_1_2_2_0_2  -0.9294795575379472
    rx_1_2    cone_dt_1_2_2_0_3  -0.9294795575379474
    rx_1_2    cone_dt_1_2_2_0_4  -0.8661370617293314
    rx_1_2    cone_dt_1_2_2_0_5  0.46874999999999994
    rx_1_2    cone_dt_1_2_2_1_1  -0.9294795575379472
    rx_1_2    cone_dt_1_2_2_1_2  -0.8661370617293315
    rx_1_2    cone_dt_1_2_2_1_3  -0.743768756523033
    rx_1_2    cone_dt_1_2_2_1_4  -0.5707138396956757
    rx_1_2    cone_dt_1_2_2_1_5  0.8118988160479111
    rx_1_2    cone_dt_1_2_2_2_0  -0.46874999999999994
    rx_1_2    cone_dt_1_2_2_2_1  -0.743768756523033
    rx_1_2    cone_dt_1_2_2_2_2  -0.5707138396956757
    rx_1_2    cone_dt_1_2_2_2_3  -0.35876571784227174
    rx_1_2    cone_dt_1_2_2_2_4  -0.12236830520629864
    rx_1_2    cone_dt_1_2_2_2_5  0.9375
    rx_1_2    cone_dt_1_2_2_3_0  -0.8118988160479113
    rx_1_2    cone_dt_1_2_2_3_1  -0.3587657178422717
    rx_1_2    cone_dt_1_2_2_3_2  -0.12236830520629817
    rx_1_2    cone_dt_1_2_2_3_3  0.12236830520629804
    rx_1_2    cone_dt_1_2_2_3_4  0.35876571784227235
    rx_1_2    cone_dt_1_2_2_3_5  0.811898816047911
    rx_1_2    cone_dt_1_2_2_4_0  -0.9375
    rx_1_2    cone_dt_1_2_2_4_1  0.12236830520629814
    rx_1_2    cone_dt_1_2_2_4_2  0.35876571784227174
    rx_1_2    cone_dt_1_2_2_4_3  0.5707138396956755
    rx_1_2    cone_dt_1_2_2_4_4  0.7437687565230329
    rx_1_2    cone_dt_1_2_2_4_5  0.46875000000000033
    rx_1_2    cone_dt_1_2_2_5_0  -0.811898816047911
    rx_1_2    cone_dt_1_2_2_5_1  0.5707138396956758
    rx_1_2    cone_dt_1_2_2_5_2  0.7437687565230329
    rx_1_2    cone_dt_1_2_2_5_3  0.8661370617293315
    rx_1_2    cone_dt_1_2_2_5_4  0.9294795575379474
    rx_1_2    cone_dt_1_2_2_6_0  -0.46874999999999994
    rx_1_2    cone_dt_1_2_2_6_1  0.8661370617293315
    rx_1_2    cone_dt_1_2_2_6_2  0.9294795575379474
    rx_1_2    cone_dt_1_2_2_6_3  0.9294795575379472
    rx_1_2    cone_dt_1_2_2_6_4  0.8661370617293314
    rx_1_2    cone_dt_1_2_2_6_5  -0.4687500000000001
    rx_1_2    cone_dt_1_2_2_7_1  0.9294795575379472
    rx_1_2    cone_dt_1_2_2_7_2  0.8661370617293312
    rx_1_2    cone_dt_1_2_2_7_3  0.7437687565230334
    rx_1_2    cone_dt_1_2_2_7_4  0.5707138396956758
    rx_1_2    cone_dt_1_2_2_7_5  -0.811898816047911
    rx_1_2    cone_dt_1_2_2_8_0  0.4687499999999998
    rx_1_2    cone_dt_1_2_2_8_1  0.7437687565230334
    rx_1_2    cone_dt_1_2_2_8_2  0.5707138396956758
    rx_1_2    cone_dt_1_2_2_8_3  0.3587657178422718
    rx_1_2    cone_dt_1_2_2_8_4  0.1223683052062983
    rx_1_2    cone_dt_1_2_2_8_5  -0.9375
    rx_1_2    cone_dt_1_2_2_9_0  0.811898816047911
    rx_1_2    cone_dt_1_2_2_9_1  0.3587657178422719
    rx_1_2    cone_dt_1_2_2_9_2  0.12236830520629897
    rx_1_2    cone_dt_1_2_2_9_3  -0.12236830520629824
    rx_1_2    cone_dt_1_2_2_9_4  -0.3587657178422708
    rx_1_2    cone_dt_1_2_2_9_5  -0.8118988160479116
    rx_1_2    cone_dt_1_2_2_10_0  0.9375
    rx_1_2    cone_dt_1_2_2_10_1  -0.12236830520629824
    rx_1_2    cone_dt_1_2_2_10_2  -0.3587657178422713
    rx_1_2    cone_dt_1_2_2_10_3  -0.5707138396956755
    rx_1_2    cone_dt_1_2_2_10_4  -0.7437687565230326
    rx_1_2    cone_dt_1_2_2_10_5  -0.46875000000000044
    rx_1_2    cone_dt_1_2_2_11_0  0.8118988160479116
    rx_1_2    cone_dt_1_2_2_11_1  -0.5707138396956749
    rx_1_2    cone_dt_1_2_2_11_2  -0.7437687565230324
    rx_1_2    cone_dt_1_2_2_11_3  -0.8661370617293314
    rx_1_2    cone_dt_1_2_2_11_4  -0.9294795575379471
    rx_1_2    los_dt_0_1_0_1_6_1  0.0625
    rx_1_2    los_dt_0_1_0_1_7_1  0.054126587736527426
    rx_1_2    los_dt_0_1_0_1_8_1  0.03125000000000003
    rx_1_2    los_0_1_0_2_6_1  1
    rx_1_2    los_dt_0_1_0_2_6_1  0.9375
    rx_1_2    los_0_1_0_2_7_1  0.8660254037844388
    rx_1_2    los_dt_0_1_0_2_7_1  0.8118988160479114
    rx_1_2    los_0_1_0_2_8_1  0.5000000000000004
    rx_1_2    los_dt_0_1_0_2_8_1  0.46875000000000044
    rx_1_2    los_dt_1_2_0_1_0_0  -0.0625
    rx_1_2    los_dt_1_2_0_1_1_0  -0.05412658773652742
    rx_1_2    los_dt_1_2_0_1_2_0  -0.03125000000000001
    rx_1_2    los_dt_1_2_0_1_4_0  0.031249999999999986
    rx_1_2    los_dt_1_2_0_1_5_0  0.05412658773652742
    rx_1_2    los_dt_1_2_0_1_6_0  0.0625
    rx_1_2    los_dt_1_2_0_1_7_0  0.054126587736527426
    rx_1_2    los_dt_1_2_0_1_8_0  0.03125000000000003
    rx_1_2    los_dt_1_2_0_1_10_0  -0.03125000000000001
    rx_1_2    los_dt_1_2_0_1_11_0  -0.0541265877365274
    rx_1_2    los_1_2_0_2_0_0  -1
    rx_1_2    los_dt_1_2_0_2_0_0  -0.9375
    rx_1_2    los_1_2_0_2_1_0  -0.8660254037844387
    rx_1_2    los_dt_1_2_0_2_1_0  -0.8118988160479113
    rx_1_2    los_1_2_0_2_2_0  -0.5000000000000001
    rx_1_2    los_dt_1_2_0_2_2_0  -0.4687500000000001
    rx_1_2    los_1_2_0_2_4_0  0.4999999999999998
    rx_1_2    los_dt_1_2_0_2_4_0  0.4687499999999998
    rx_1_2    los_1_2_0_2_5_0  0.8660254037844387
    rx_1_2    los_dt_1_2_0_2_5_0  0.8118988160479113
    rx_1_2    los_1_2_0_2_6_0  1
    rx_1_2    los_dt_1_2_0_2_6_0  0.9375
    rx_1_2    los_1_2_0_2_7_0  0.8660254037844388
    rx_1_2    los_dt_1_2_0_2_7_0  0.8118988160479114
    rx_1_2    los_1_2_0_2_8_0  0.5000000000000004
    rx_1_2    los_dt_1_2_0_2_8_0  0.46875000000000044
    rx_1_2    los_1_2_0_2_10_0  -0.5000000000000001
    rx_1_2    los_dt_1_2_0_2_10_0  -0.4687500000000001
    rx_1_2    los_1_2_0_2_11_0  -0.8660254037844384
    rx_1_2    los_dt_1_2_0_2_11_0  -0.811898816047911
    rx_1_2    los_dt_0_1_1_1_0_1  -0.0625
    rx_1_2    los_dt_0_1_1_1_1_1  -0.05412658773652742
    rx_1_2    los_dt_0_1_1_1_2_1  -0.03125000000000001
    rx_1_2    los_dt_0_1_1_1_4_1  0.031249999999999986
    rx_1_2    los_dt_0_1_1_1_11_1  -0.0541265877365274
    rx_1_2    los_0_1_1_2_0_1  -1
    rx_1_2    los_dt_0_1_1_2_0_1  -0.9375
    rx_1_2    los_0_1_1_2_1_1  -0.8660254037844387
    rx_1_2    los_dt_0_1_1_2_1_1  -0.8118988160479113
    rx_1_2    los_0_1_1_2_2_1  -0.5000000000000001
    rx_1_2    los_dt_0_1_1_2_2_1  -0.4687500000000001
    rx_1_2    los_0_1_1_2_4_1  0.4999999999999998
    rx_1_2    los_dt_0_1_1_2_4_1  0.4687499999999998
    rx_1_2    los_0_1_1_2_11_1  -0.8660254037844384
    rx_1_2    los_dt_0_1_1_2_11_1  -0.811898816047911
    rx_1_2    los_dt_1_2_1_1_0_0  -0.0625
    rx_1_2    los_dt_1_2_1_1_1_0  -0.05412658773652742
    rx_1_2    los_dt_1_2_1_1_2_0  -0.03125000000000001
    rx_1_2    los_dt_1_2_1_1_4_0  0.031249999999999986
    rx_1_2    los_dt_1_2_1_1_5_0  0.05412658773652742
    rx_1_2    los_dt_1_2_1_1_6_0  0.0625
    rx_1_2    los_dt_1_2_1_1_7_0  0.054126587736527426
    rx_1_2    los_dt_1_2_1_1_8_0  0.03125000000000003
    rx_1_2    los_dt_1_2_1_1_10_0  -0.03125000000000001
    rx_1_2    los_dt_1_2_1_1_11_0  -0.0541265877365274
    rx_1_2    los_1_2_1_2_0_0  -1
    rx_1_2    los_dt_1_2_1_2_0_0  -0.9375
    rx_1_2    los_1_2_1_2_1_0  -0.8660254037844387
    rx_1_2    los_dt_1_2_1_2_1_0  -0.8118988160479113
    rx_1_2    los_1_2_1_2_2_0  -0.5000000000000001
    rx_1_2    los_dt_1_2_1_2_2_0  -0.4687500000000001
    rx_1_2    los_1_2_1_2_4_0  0.4999999999999998
    rx_1_2    los_dt_1_2_1_2_4_0  0.4687499999999998
    rx_1_2    los_1_2_1_2_5_0  0.8660254037844387
    rx_1_2    los_dt_1_2_1_2_5_0  0.8118988160479113
    rx_1_2    los_1_2_1_2_6_0  1
    rx_1_2    los_dt_1_2_1_2_6_0  0.9375
    rx_1_2    los_1_2_1_2_7_0  0.8660254037844388
    rx_1_2    los_dt_1_2_1_2_7_0  0.8118988160479114
    rx_1_2    los_1_2_1_2_8_0  0.5000000000000004
    rx_1_2    los_dt_1_2_1_2_8_0  0.46875000000000044
    rx_1_2    los_1_2_1_2_10_0  -0.5000000000000001
    rx_1_2    los_dt_1_2_1_2_10_0  -0.4687500000000001
    rx_1_2    los_1_2_1_2_11_0  -0.8660254037844384
    rx_1_2    los_dt_1_2_1_2_11_0  -0.811898816047911
    rx_1_2    los_dt_0_1_2_1_0_1  -0.0625
    rx_1_2    los_dt_0_1_2_1_1_1  -0.05412658773652742
    rx_1_2    los_dt_0_1_2_1_2_1  -0.03125000000000001
    rx_1_2    los_dt_0_1_2_1_10_1  -0.03125000000000001
    rx_1_2    los_dt_0_1_2_1_11_1  -0.0541265877365274
    rx_1_2    los_dt_0_1_2_1_13_1  -0.06114685644493382
    rx_1_2    los_0_1_2_2_0_1  -1
    rx_1_2    los_dt_0_1_2_2_0_1  -0.9375
    rx_1_2    los_0_1_2_2_1_1  -0.8660254037844387
    rx_1_2    los_dt_0_1_2_2_1_1  -0.8118988160479113
    rx_1_2    los_0_1_2_2_2_1  -0.5000000000000001
    rx_1_2    los_dt_0_1_2_2_2_1  -0.4687500000000001
    rx_1_2    los_0_1_2_2_10_1  -0.5000000000000001
    rx_1_2    los_dt_0_1_2_2_10_1  -0.4687500000000001
    rx_1_2    los_0_1_2_2_11_1  -0.8660254037844384
    rx_1_2    los_dt_0_1_2_2_11_1  -0.811898816047911
    rx_1_2    los_0_1_2_2_13_1  -0.9783497031189411
    rx_1_2    los_dt_0_1_2_2_13_1  -0.9172028466740073
    rx_1_2    los_dt_1_2_2_1_0_0  -0.0625
    rx_1_2    los_dt_1_2_2_1_1_0  -0.05412658773652742
    rx_1_2    los_dt_1_2_2_1_2_0  -0.03125000000000001
    rx_1_2    los_dt_1_2_2_1_5_0  0.05412658773652742
    rx_1_2    los_dt_1_2_2_1_6_0  0.0625
    rx_1_2    los_dt_1_2_2_1_7_0  0.054126587736527426
    rx_1_2    los_dt_1_2_2_1_8_0  0.03125000000000003
    rx_1_2    los_dt_1_2_2_1_10_0  -0.03125000000000001
    rx_1_2    los_dt_1_2_2_1_11_0  -0.0541265877365274
    rx_1_2    los_dt_1_2_2_1_12_0  0.009685485552825756
    rx_1_2    los_dt_1_2_2_1_13_0  -0.06114685644493382
    rx_1_2    los_dt_1_2_2_1_14_0  -0.01572711573530946
    rx_1_2    los_dt_1_2_2_1_15_0  0.061159361561671816
    rx_1_2    los_1_2_2_2_0_0  -1
    rx_1_2    los_dt_1_2_2_2_0_0  -0.9375
    rx_1_2    los_1_2_2_2_1_0  -0.8660254037844387
    rx_1_2    los_dt_1_2_2_2_1_0  -0.8118988160479113
    rx_1_2    los_1_2_2_2_2_0  -0.5000000000000001
    rx_1_2    los_dt_1_2_2_2_2_0  -0.4687500000000001
    rx_1_2    los_1_2_2_2_5_0  0.8660254037844387
    rx_1_2    los_dt_1_2_2_2_5_0  0.8118988160479113
    rx_1_2    los_1_2_2_2_6_0  1
    rx_1_2    los_dt_1_2_2_2_6_0  0.9375
    rx_1_2    los_1_2_2_2_7_0  0.8660254037844388
    rx_1_2    los_dt_1_2_2_2_7_0  0.8118988160479114
    rx_1_2    los_1_2_2_2_8_0  0.5000000000000004
    rx_1_2    los_dt_1_2_2_2_8_0  0.46875000000000044
    rx_1_2    los_1_2_2_2_10_0  -0.5000000000000001
    rx_1_2    los_dt_1_2_2_2_10_0  -0.4687500000000001
    rx_1_2    los_1_2_2_2_11_0  -0.8660254037844384
    rx_1_2    los_dt_1_2_2_2_11_0  -0.811898816047911
    rx_1_2    los_1_2_2_2_12_0  0.1549677688452121
    rx_1_2    los_dt_1_2_2_2_12_0  0.14528228329238635
    rx_1_2    los_1_2_2_2_13_0  -0.9783497031189411
    rx_1_2    los_dt_1_2_2_2_13_0  -0.9172028466740073
    rx_1_2    los_1_2_2_2_14_0  -0.25163385176495134
    rx_1_2    los_dt_1_2_2_2_14_0  -0.23590673602964188
    rx_1_2    los_1_2_2_2_15_0  0.978549784986749
    rx_1_2    los_dt_1_2_2_2_15_0  0.9173904234250773
    rx_1_2    front_0_1_2_0_0  -0.49999999999999994
    rx_1_2    front_0_1_2_2_0  0.49999999999999994
    rx_1_2    front_0_1_2_3_0  0.8660254037844387
    rx_1_2    front_0_1_2_4_0  1
    rx_1_2    front_0_1_2_5_0  0.8660254037844384
    rx_1_2    front_0_1_2_6_0  0.49999999999999994
    rx_1_2    front_0_1_2_8_0  -0.4999999999999998
    rx_1_2    front_0_1_2_9_0  -0.8660254037844384
    rx_1_2    front_0_1_2_10_0  -1
    rx_1_2    front_0_1_2_11_0  -0.866025403784439
    rx_1_2    front_0_1_2_0_1  0.9238795325112868
    rx_1_2    front_0_1_2_1_1  0.9914448613738104
    rx_1_2    front_0_1_2_2_1  0.7933533402912352
    rx_1_2    front_0_1_2_3_1  0.3826834323650898
    rx_1_2    front_0_1_2_4_1  -0.13052619222005135
    rx_1_2    front_0_1_2_5_1  -0.6087614290087209
    rx_1_2    front_0_1_2_6_1  -0.9238795325112868
    rx_1_2    front_0_1_2_7_1  -0.9914448613738104
    rx_1_2    front_0_1_2_8_1  -0.7933533402912356
    rx_1_2    front_0_1_2_9_1  -0.38268343236509
    rx_1_2    front_0_1_2_10_1  0.13052619222005146
    rx_1_2    front_0_1_2_11_1  0.6087614290087199
    rx_1_2    front_0_1_2_0_2  0.9914448613738104
    rx_1_2    front_0_1_2_1_2  0.9238795325112868
    rx_1_2    front_0_1_2_2_2  0.6087614290087208
    rx_1_2    front_0_1_2_3_2  0.13052619222005138
    rx_1_2    front_0_1_2_4_2  -0.38268343236508984
    rx_1_2    front_0_1_2_5_2  -0.793353340291235
    rx_1_2    front_0_1_2_6_2  -0.9914448613738106
    rx_1_2    front_0_1_2_7_2  -0.9238795325112866
    rx_1_2    front_0_1_2_8_2  -0.6087614290087209
    rx_1_2    front_0_1_2_9_2  -0.13052619222005224
    rx_1_2    front_0_1_2_10_2  0.3826834323650894
    rx_1_2    front_0_1_2_11_2  0.7933533402912346
    rx_1_2    front_0_1_2_0_3  0.9914448613738106
    rx_1_2    front_0_1_2_1_3  0.7933533402912352
    rx_1_2    front_0_1_2_2_3  0.38268343236508984
    rx_1_2    front_0_1_2_3_3  -0.13052619222005124
    rx_1_2    front_0_1_2_4_3  -0.6087614290087204
    rx_1_2    front_0_1_2_5_3  -0.9238795325112868
    rx_1_2    front_0_1_2_6_3  -0.9914448613738104
    rx_1_2    front_0_1_2_7_3  -0.7933533402912356
    rx_1_2    front_0_1_2_8_3  -0.3826834323650899
    rx_1_2    front_0_1_2_9_3  0.13052619222005146
    rx_1_2    front_0_1_2_10_3  0.6087614290087205
    rx_1_2    front_0_1_2_11_3  0.9238795325112867
    rx_1_2    front_0_1_2_0_4  0.9238795325112867
    rx_1_2    front_0_1_2_1_4  0.6087614290087208
    rx_1_2    front_0_1_2_2_4  0.13052619222005188
    rx_1_2    front_0_1_2_3_4  -0.3826834323650905
    rx_1_2    front_0_1_2_4_4  -0.793353340291235
    rx_1_2    front_0_1_2_5_4  -0.9914448613738106
    rx_1_2    front_0_1_2_6_4  -0.9238795325112867
    rx_1_2    front_0_1_2_7_4  -0.6087614290087209
    rx_1_2    front_0_1_2_8_4  -0.13052619222005152
    rx_1_2    front_0_1_2_9_4  0.38268343236508884
    rx_1_2    front_0_1_2_10_4  0.7933533402912348
    rx_1_2    front_0_1_2_11_4  0.9914448613738103
    rx_1_2    front_0_1_2_0_5  -0.49999999999999994
    rx_1_2    front_0_1_2_1_5  -0.8660254037844386
    rx_1_2    front_0_1_2_2_5  -1
    rx_1_2    front_0_1_2_3_5  -0.8660254037844384
    rx_1_2    front_0_1_2_4_5  -0.5000000000000003
    rx_1_2    front_0_1_2_6_5  0.5000000000000001
    rx_1_2    front_0_1_2_7_5  0.8660254037844384
    rx_1_2    front_0_1_2_8_5  1
    rx_1_2    front_0_1_2_9_5  0.866025403784439
    rx_1_2    front_0_1_2_10_5  0.5000000000000004
    rx_1_2    seg_1_0_1_1_1  -1
    rx_1_2    seg_1_0_1_3_1  1
    rx_1_2    seg_1_0_2_1_0  -1
    rx_1_2    seg_1_0_2_3_0  1
    rx_1_2    seg_1_1_1_1_1  -1
    rx_1_2    seg_1_1_1_3_1  1
    rx_1_2    seg_1_1_2_1_0  -1
    rx_1_2    seg_1_1_2_3_0  1
    rx_1_2    seg_1_2_1_0_1  0.1549677688452121
    rx_1_2    seg_1_2_1_2_1  -0.9783497031189413
    rx_1_2    seg_1_2_1_3_1  -1
    rx_1_2    seg_1_2_1_4_1  -0.25163385176495134
    rx_1_2    seg_1_2_2_0_0  0.1549677688452121
    rx_1_2    seg_1_2_2_2_0  -0.9783497031189413
    rx_1_2    seg_1_2_2_3_0  -1
    rx_1_2    seg_1_2_2_4_0  -0.25163385176495134
    rx_1_2    sweep_0_1_1_xp_2  1
    rx_1_2    sweep_0_1_1_xn_2  -1
    rx_1_2    sweep_1_2_1_xp_2  -1
    rx_1_2    sweep_1_2_1_xn_2  1
    rx_1_2    sweep_0_1_2_xp_0  1
    rx_1_2    sweep_0_1_2_xp_1  1
    rx_1_2    sweep_0_1_2_xn_0  -1
    rx_1_2    sweep_0_1_2_xn_1  -1
    rx_1_2    sweep_1_2_2_xp_0  -1
    rx_1_2    sweep_1_2_2_xp_1  -1
    rx_1_2    sweep_1_2_2_xn_0  1
    rx_1_2    sweep_1_2_2_xn_1  1
    ry_1_2    dy_def_1_1  -1
    ry_1_2    dy_def_1_2  1
    ry_1_2    cone_0_1_2_0_0  -0.8660254037844387
    ry_1_2    cone_0_1_2_0_1  -0.38268343236508895
    ry_1_2    cone_0_1_2_0_5  0.8660254037844387
    ry_1_2    cone_0_1_2_1_0  -1
    ry_1_2    cone_0_1_2_1_5  0.5000000000000001
    ry_1_2    cone_0_1_2_2_0  -0.8660254037844387
    ry_1_2    cone_0_1_2_3_0  -0.4999999999999998
    ry_1_2    cone_0_1_2_3_5  -0.5000000000000003
    ry_1_2    cone_0_1_2_4_5  -0.8660254037844385
    ry_1_2    cone_0_1_2_5_0  0.5000000000000004
    ry_1_2    cone_0_1_2_5_3  0.38268343236509106
    ry_1_2    cone_0_1_2_5_4  0.1305261922200492
    ry_1_2    cone_0_1_2_5_5  -1
    ry_1_2    cone_0_1_2_6_0  0.8660254037844387
    ry_1_2    cone_0_1_2_6_1  0.3826834323650905
    ry_1_2    cone_0_1_2_6_2  0.1305261922200499
    ry_1_2    cone_0_1_2_6_3  -0.13052619222005132
    ry_1_2    cone_0_1_2_6_4  -0.3826834323650906
    ry_1_2    cone_0_1_2_6_5  -0.8660254037844386
    ry_1_2    cone_0_1_2_7_0  1
    ry_1_2    cone_0_1_2_7_1  -0.1305261922200525
    ry_1_2    cone_0_1_2_7_2  -0.3826834323650897
    ry_1_2    cone_0_1_2_7_3  -0.6087614290087194
    ry_1_2    cone_0_1_2_7_4  -0.7933533402912364
    ry_1_2    cone_0_1_2_7_5  -0.5000000000000006
    ry_1_2    cone_0_1_2_8_0  0.8660254037844387
    ry_1_2    cone_0_1_2_8_1  -0.6087614290087197
    ry_1_2    cone_0_1_2_8_2  -0.7933533402912362
    ry_1_2    cone_0_1_2_8_3  -0.9238795325112862
    ry_1_2    cone_0_1_2_8_4  -0.9914448613738106
    ry_1_2    cone_0_1_2_9_0  0.5000000000000006
    ry_1_2    cone_0_1_2_9_1  -0.9238795325112862
    ry_1_2    cone_0_1_2_9_2  -0.9914448613738105
    ry_1_2    cone_0_1_2_9_3  -0.9914448613738105
    ry_1_2    cone_0_1_2_9_4  -0.9238795325112876
    ry_1_2    cone_0_1_2_9_5  0.4999999999999994
    ry_1_2    cone_0_1_2_10_1  -0.9914448613738106
    ry_1_2    cone_0_1_2_10_2  -0.9238795325112864
    ry_1_2    cone_0_1_2_10_3  -0.7933533402912362
    ry_1_2    cone_0_1_2_10_4  -0.6087614290087204
    ry_1_2    cone_0_1_2_10_5  0.8660254037844384
    ry_1_2    cone_0_1_2_11_0  -0.4999999999999994
    ry_1_2    cone_0_1_2_11_1  -0.7933533402912344
    ry_1_2    cone_0_1_2_11_2  -0.6087614290087223
    ry_1_2    cone_0_1_2_11_3  -0.38268343236509084
    ry_1_2    cone_0_1_2_11_5  1
    ry_1_2    cone_1_2_2_0_0  0.8660254037844387
    ry_1_2    cone_1_2_2_0_1  0.38268343236508895
    ry_1_2    cone_1_2_2_0_2  0.13052619222005205
    ry_1_2    cone_1_2_2_0_3  -0.13052619222005113
    ry_1_2    cone_1_2_2_0_4  -0.382683432365091
    ry_1_2    cone_1_2_2_0_5  -0.8660254037844387
    ry_1_2    cone_1_2_2_1_0  1
    ry_1_2    cone_1_2_2_1_1  -0.13052619222005232
    ry_1_2    cone_1_2_2_1_2  -0.38268343236508967
    ry_1_2    cone_1_2_2_1_3  -0.6087614290087202
    ry_1_2    cone_1_2_2_1_4  -0.7933533402912356
    ry_1_2    cone_1_2_2_1_5  -0.5000000000000001
    ry_1_2    cone_1_2_2_2_0  0.8660254037844387
    ry_1_2    cone_1_2_2_2_1  -0.6087614290087201
    ry_1_2    cone_1_2_2_2_2  -0.7933533402912354
    ry_1_2    cone_1_2_2_2_3  -0.9238795325112866
    ry_1_2    cone_1_2_2_2_4  -0.9914448613738106
    ry_1_2    cone_1_2_2_3_0  0.4999999999999998
    ry_1_2    cone_1_2_2_3_1  -0.9238795325112867
    ry_1_2    cone_1_2_2_3_2  -0.9914448613738105
    ry_1_2    cone_1_2_2_3_3  -0.9914448613738105
    ry_1_2    cone_1_2_2_3_4  -0.9238795325112867
    ry_1_2    cone_1_2_2_3_5  0.5000000000000003
    ry_1_2    cone_1_2_2_4_1  -0.9914448613738104
    ry_1_2    cone_1_2_2_4_2  -0.9238795325112867
    ry_1_2    cone_1_2_2_4_3  -0.793353340291235
    ry_1_2    cone_1_2_2_4_4  -0.6087614290087209
    ry_1_2    cone_1_2_2_4_5  0.8660254037844385
    ry_1_2    cone_1_2_2_5_0  -0.5000000000000004
    ry_1_2    cone_1_2_2_5_1  -0.7933533402912348
    ry_1_2    cone_1_2_2_5_2  -0.6087614290087203
    ry_1_2    cone_1_2_2_5_3  -0.38268343236509106
    ry_1_2    cone_1_2_2_5_4  -0.1305261922200492
    ry_1_2    cone_1_2_2_5_5  1
    ry_1_2    cone_1_2_2_6_0  -0.8660254037844387
    ry_1_2    cone_1_2_2_6_1  -0.3826834323650905
    ry_1_2    cone_1_2_2_6_2  -0.1305261922200499
    ry_1_2    cone_1_2_2_6_3  0.13052619222005132
    ry_1_2    cone_1_2_2_6_4  0.3826834323650906
    ry_1_2    cone_1_2_2_6_5  0.8660254037844386
    ry_1_2    cone_1_2_2_7_0  -1
    ry_1_2    cone_1_2_2_7_1  0.1305261922200525
    ry_1_2    cone_1_2_2_7_2  0.3826834323650897
    ry_1_2    cone_1_2_2_7_3  0.6087614290087194
    ry_1_2    cone_1_2_2_7_4  0.7933533402912364
    ry_1_2    cone_1_2_2_7_5  0.5000000000000006
    ry_1_2    cone_1_2_2_8_0  -0.8660254037844387
    ry_1_2    cone_1_2_2_8_1  0.6087614290087197
    ry_1_2    cone_1_2_2_8_2  0.7933533402912362
    ry_1_2    cone_1_2_2_8_3  0.9238795325112862
    ry_1_2    cone_1_2_2_8_4  0.9914448613738106
    ry_1_2    cone_1_2_2_9_0  -0.5000000000000006
    ry_1_2    cone_1_2_2_9_1  0.9238795325112862
    ry_1_2    cone_1_2_2_9_2  0.9914448613738105
    ry_1_2    cone_1_2_2_9_3  0.9914448613738105
    ry_1_2    cone_1_2_2_9_4  0.9238795325112876
    ry_1_2    cone_1_2_2_9_5  -0.4999999999999994
    ry_1_2    cone_1_2_2_10_1  0.9914448613738106
    ry_1_2    cone_1_2_2_10_2  0.9238795325112864
    ry_1_2    cone_1_2_2_10_3  0.7933533402912362
    ry_1_2    cone_1_2_2_10_4  0.6087614290087204
    ry_1_2    cone_1_2_2_10_5  -0.8660254037844384
    ry_1_2    cone_1_2_2_11_0  0.4999999999999994
    ry_1_2    cone_1_2_2_11_1  0.7933533402912344
    ry_1_2    cone_1_2_2_11_2  0.6087614290087223
    ry_1_2    cone_1_2_2_11_3  0.38268343236509084
    ry_1_2    cone_1_2_2_11_4  0.13052619222005102
    ry_1_2    cone_1_2_2_11_5  -1
    ry_1_2    cone_dt_1_2_1_0_0  0.05412658773652742
    ry_1_2    cone_dt_1_2_1_0_1  0.02391771452281811
    ry_1_2    cone_dt_1_2_1_0_2  0.008157887013753208
    ry_1_2    cone_dt_1_2_1_0_3  -0.008157887013753208
    ry_1_2    cone_dt_1_2_1_0_4  -0.023917714522818115
    ry_1_2    cone_dt_1_2_1_0_5  -0.05412658773652742
    ry_1_2    cone_dt_1_2_1_1_0  0.0625
    ry_1_2    cone_dt_1_2_1_1_1  -0.008157887013753208
    ry_1_2    cone_dt_1_2_1_1_2  -0.02391771452281811
    ry_1_2    cone_dt_1_2_1_1_3  -0.03804758931304505
    ry_1_2    cone_dt_1_2_1_1_4  -0.0495845837682022
    ry_1_2    cone_dt_1_2_1_1_5  -0.03125000000000001
    ry_1_2    cone_dt_1_2_1_2_0  0.05412658773652742
    ry_1_2    cone_dt_1_2_1_2_1  -0.03804758931304505
    ry_1_2    cone_dt_1_2_1_2_2  -0.0495845837682022
    ry_1_2    cone_dt_1_2_1_2_3  -0.05774247078195542
    ry_1_2    cone_dt_1_2_1_2_4  -0.06196530383586315
    ry_1_2    cone_dt_1_2_1_3_0  0.031249999999999997
    ry_1_2    cone_dt_1_2_1_3_1  -0.05774247078195543
    ry_1_2    cone_dt_1_2_1_3_2  -0.06196530383586315
    ry_1_2    cone_dt_1_2_1_3_3  -0.06196530383586315
    ry_1_2    cone_dt_1_2_1_3_4  -0.0577424707819554
    ry_1_2    cone_dt_1_2_1_3_5  0.031250000000000014
    ry_1_2    cone_dt_1_2_1_4_1  -0.06196530383586315
    ry_1_2    cone_dt_1_2_1_4_2  -0.05774247078195542
    ry_1_2    cone_dt_1_2_1_4_3  -0.049584583768202205
    ry_1_2    cone_dt_1_2_1_4_4  -0.03804758931304504
    ry_1_2    cone_dt_1_2_1_4_5  0.0541265877365274
    ry_1_2    cone_dt_1_2_1_5_0  -0.031250000000000014
    ry_1_2    cone_dt_1_2_1_5_1  -0.049584583768202184
    ry_1_2    cone_dt_1_2_1_5_2  -0.03804758931304504
    ry_1_2    cone_dt_1_2_1_5_3  -0.023917714522818094
    ry_1_2    cone_dt_1_2_1_5_4  -0.00815788701375322
    ry_1_2    cone_dt_1_2_1_5_5  0.0625
    ry_1_2    cone_dt_1_2_1_6_0  -0.05412658773652742
    ry_1_2    cone_dt_1_2_1_6_1  -0.023917714522818094
    ry_1_2    cone_dt_1_2_1_6_2  -0.00815788701375322
    ry_1_2    cone_dt_1_2_1_6_3  0.008157887013753203
    ry_1_2    cone_dt_1_2_1_6_4  0.023917714522818136
    ry_1_2    cone_dt_1_2_1_6_5  0.05412658773652741
    ry_1_2    cone_dt_1_2_1_7_0  -0.0625
    ry_1_2    cone_dt_1_2_1_7_1  0.008157887013753203
    ry_1_2    cone_dt_1_2_1_7_2  0.023917714522818125
    ry_1_2    cone_dt_1_2_1_7_3  0.03804758931304501
    ry_1_2    cone_dt_1_2_1_7_4  0.049584583768202184
    ry_1_2    cone_dt_1_2_1_7_5  0.03125000000000003
    ry_1_2    cone_dt_1_2_1_8_0  -0.05412658773652742
    ry_1_2    cone_dt_1_2_1_8_1  0.03804758931304501
    ry_1_2    cone_dt_1_2_1_8_2  0.049584583768202184
    ry_1_2    cone_dt_1_2_1_8_3  0.05774247078195542
    ry_1_2    cone_dt_1_2_1_8_4  0.06196530383586316
    ry_1_2    cone_dt_1_2_1_9_0  -0.03125000000000003
    ry_1_2    cone_dt_1_2_1_9_1  0.057742470781955414
    ry_1_2    cone_dt_1_2_1_9_2  0.06196530383586314
    ry_1_2    cone_dt_1_2_1_9_3  0.06196530383586315
    ry_1_2    cone_dt_1_2_1_9_4  0.05774247078195544
    ry_1_2    cone_dt_1_2_1_9_5  -0.031249999999999962
    ry_1_2    cone_dt_1_2_1_10_1  0.06196530383586315
    ry_1_2    cone_dt_1_2_1_10_2  0.05774247078195543
    ry_1_2    cone_dt_1_2_1_10_3  0.049584583768202205
    ry_1_2    cone_dt_1_2_1_10_4  0.03804758931304507
    ry_1_2    cone_dt_1_2_1_10_5  -0.0541265877365274
    ry_1_2    cone_dt_1_2_1_11_0  0.031249999999999962
    ry_1_2    cone_dt_1_2_1_11_1  0.04958458376820223
    ry_1_2    cone_dt_1_2_1_11_2  0.038047589313045076
    ry_1_2    cone_dt_1_2_1_11_3  0.02391771452281814
    ry_1_2    cone_dt_1_2_1_11_4  0.008157887013753293
    ry_1_2    cone_dt_1_2_1_11_5  -0.0625
    ry_1_2    cone_dt_1_2_2_0_0  0.8118988160479113
    ry_1_2    cone_dt_1_2_2_0_1  0.3587657178422717
    ry_1_2    cone_dt_1_2_2_0_2  0.12236830520629811
    ry_1_2    cone_dt_1_2_2_0_3  -0.12236830520629811
    ry_1_2    cone_dt_1_2_2_0_4  -0.35876571784227174
    ry_1_2    cone_dt_1_2_2_0_5  -0.8118988160479113
    ry_1_2    cone_dt_1_2_2_1_0  0.9375
    ry_1_2    cone_dt_1_2_2_1_1  -0.12236830520629811
    ry_1_2    cone_dt_1_2_2_1_2  -0.3587657178422717
    ry_1_2    cone_dt_1_2_2_1_3  -0.5707138396956757
    ry_1_2    cone_dt_1_2_2_1_4  -0.743768756523033
    ry_1_2    cone_dt_1_2_2_1_5  -0.4687500000000001
    ry_1_2    cone_dt_1_2_2_2_0  0.8118988160479113
    ry_1_2    cone_dt_1_2_2_2_1  -0.5707138396956757
    ry_1_2    cone_dt_1_2_2_2_2  -0.743768756523033
    ry_1_2    cone_dt_1_2_2_2_3  -0.8661370617293314
    ry_1_2    cone_dt_1_2_2_2_4  -0.9294795575379472
    ry_1_2    cone_dt_1_2_2_3_0  0.46874999999999994
    ry_1_2    cone_dt_1_2_2_3_1  -0.8661370617293315
    ry_1_2    cone_dt_1_2_2_3_2  -0.9294795575379472
    ry_1_2    cone_dt_1_2_2_3_3  -0.9294795575379472
    ry_1_2    cone_dt_1_2_2_3_4  -0.866137061729331
    ry_1_2    cone_dt_1_2_2_3_5  0.4687500000000002
    ry_1_2    cone_dt_1_2_2_4_1  -0.9294795575379472
    ry_1_2    cone_dt_1_2_2_4_2  -0.8661370617293314
    ry_1_2    cone_dt_1_2_2_4_3  -0.7437687565230331
    ry_1_2    cone_dt_1_2_2_4_4  -0.5707138396956756
    ry_1_2    cone_dt_1_2_2_4_5  0.811898816047911
    ry_1_2    cone_dt_1_2_2_5_0  -0.4687500000000002
    ry_1_2    cone_dt_1_2_2_5_1  -0.7437687565230328
    ry_1_2    cone_dt_1_2_2_5_2  -0.5707138396956756
    ry_1_2    cone_dt_1_2_2_5_3  -0.3587657178422714
    ry_1_2    cone_dt_1_2_2_5_4  -0.1223683052062983
    ry_1_2    cone_dt_1_2_2_5_5  0.9375
    ry_1_2    cone_dt_1_2_2_6_0  -0.8118988160479113
    ry_1_2    cone_dt_1_2_2_6_1  -0.3587657178422714
    ry_1_2    cone_dt_1_2_2_6_2  -0.1223683052062983
    ry_1_2    cone_dt_1_2_2_6_3  0.12236830520629804
    ry_1_2    cone_dt_1_2_2_6_4  0.358765717842272
    ry_1_2    cone_dt_1_2_2_6_5  0.8118988160479111
    ry_1_2    cone_dt_1_2_2_7_0  -0.9375
    ry_1_2    cone_dt_1_2_2_7_1  0.12236830520629804
    ry_1_2    cone_dt_1_2_2_7_2  0.3587657178422719
    ry_1_2    cone_dt_1_2_2_7_3  0.5707138396956752
    ry_1_2    cone_dt_1_2_2_7_4  0.7437687565230328
    ry_1_2    cone_dt_1_2_2_7_5  0.46875000000000044
    ry_1_2    cone_dt_1_2_2_8_0  -0.8118988160479113
    ry_1_2    cone_dt_1_2_2_8_1  0.5707138396956752
    ry_1_2    cone_dt_1_2_2_8_2  0.7437687565230328
    ry_1_2    cone_dt_1_2_2_8_3  0.8661370617293314
    ry_1_2    cone_dt_1_2_2_8_4  0.9294795575379474
    ry_1_2    cone_dt_1_2_2_9_0  -0.46875000000000044
    ry_1_2    cone_dt_1_2_2_9_1  0.8661370617293312
    ry_1_2    cone_dt_1_2_2_9_2  0.9294795575379471
    ry_1_2    cone_dt_1_2_2_9_3  0.9294795575379472
    ry_1_2    cone_dt_1_2_2_9_4  0.8661370617293316
    ry_1_2    cone_dt_1_2_2_9_5  -0.46874999999999944
    ry_1_2    cone_dt_1_2_2_10_1  0.9294795575379472
    ry_1_2    cone_dt_1_2_2_10_2  0.8661370617293315
    ry_1_2    cone_dt_1_2_2_10_3  0.7437687565230331
    ry_1_2    cone_dt_1_2_2_10_4  0.570713839695676
    ry_1_2    cone_dt_1_2_2_10_5  -0.811898816047911
    ry_1_2    cone_dt_1_2_2_11_0  0.46874999999999944
    ry_1_2    cone_dt_1_2_2_11_1  0.7437687565230335
    ry_1_2    cone_dt_1_2_2_11_2  0.5707138396956761
    ry_1_2    cone_dt_1_2_2_11_3  0.35876571784227207
    ry_1_2    cone_dt_1_2_2_11_4  0.12236830520629939
    ry_1_2    cone_dt_1_2_2_11_5  -0.9375
    ry_1_2    los_dt_0_1_0_1_7_1  0.031249999999999983
    ry_1_2    los_dt_0_1_0_1_8_1  0.0541265877365274
    ry_1_2    los_0_1_0_2_7_1  0.4999999999999997
    ry_1_2    los_dt_0_1_0_2_7_1  0.4687499999999997
    ry_1_2    los_0_1_0_2_8_1  0.8660254037844384
    ry_1_2    los_dt_0_1_0_2_8_1  0.811898816047911
    ry_1_2    los_dt_1_2_0_1_1_0  -0.031249999999999997
    ry_1_2    los_dt_1_2_0_1_2_0  -0.05412658773652741
    ry_1_2    los_dt_1_2_0_1_4_0  -0.05412658773652742
    ry_1_2    los_dt_1_2_0_1_5_0  -0.031249999999999997
    ry_1_2    los_dt_1_2_0_1_7_0  0.031249999999999983
    ry_1_2    los_dt_1_2_0_1_8_0  0.0541265877365274
    ry_1_2    los_dt_1_2_0_1_9_0  0.0625
    ry_1_2    los_dt_1_2_0_1_10_0  0.05412658773652741
    ry_1_2    los_dt_1_2_0_1_11_0  0.03125000000000003
    ry_1_2    los_1_2_0_2_1_0  -0.49999999999999994
    ry_1_2    los_dt_1_2_0_2_1_0  -0.46874999999999994
    ry_1_2    los_1_2_0_2_2_0  -0.8660254037844386
    ry_1_2    los_dt_1_2_0_2_2_0  -0.8118988160479111
    ry_1_2    los_1_2_0_2_4_0  -0.8660254037844387
    ry_1_2    los_dt_1_2_0_2_4_0  -0.8118988160479113
    ry_1_2    los_1_2_0_2_5_0  -0.49999999999999994
    ry_1_2    los_dt_1_2_0_2_5_0  -0.46874999999999994
    ry_1_2    los_1_2_0_2_7_0  0.4999999999999997
    ry_1_2    los_dt_1_2_0_2_7_0  0.4687499999999997
    ry_1_2    los_1_2_0_2_8_0  0.8660254037844384
    ry_1_2    los_dt_1_2_0_2_8_0  0.811898816047911
    ry_1_2    los_1_2_0_2_9_0  1
    ry_1_2    los_dt_1_2_0_2_9_0  0.9375
    ry_1_2    los_1_2_0_2_10_0  0.8660254037844386
    ry_1_2    los_dt_1_2_0_2_10_0  0.8118988160479111
    ry_1_2    los_1_2_0_2_11_0  0.5000000000000004
    ry_1_2    los_dt_1_2_0_2_11_0  0.46875000000000044
    ry_1_2    los_dt_0_1_1_1_1_1  -0.031249999999999997
    ry_1_2    los_dt_0_1_1_1_2_1  -0.05412658773652741
    ry_1_2    los_dt_0_1_1_1_3_1  -0.0625
    ry_1_2    los_dt_0_1_1_1_4_1  -0.05412658773652742
    ry_1_2    los_dt_0_1_1_1_11_1  0.03125000000000003
    ry_1_2    los_0_1_1_2_1_1  -0.49999999999999994
    ry_1_2    los_dt_0_1_1_2_1_1  -0.46874999999999994
    ry_1_2    los_0_1_1_2_2_1  -0.8660254037844386
    ry_1_2    los_dt_0_1_1_2_2_1  -0.8118988160479111
    ry_1_2    los_0_1_1_2_3_1  -1
    ry_1_2    los_dt_0_1_1_2_3_1  -0.9375
    ry_1_2    los_0_1_1_2_4_1  -0.8660254037844387
    ry_1_2    los_dt_0_1_1_2_4_1  -0.8118988160479113
    ry_1_2    los_0_1_1_2_11_1  0.5000000000000004
    ry_1_2    los_dt_0_1_1_2_11_1  0.46875000000000044
    ry_1_2    los_dt_1_2_1_1_1_0  -0.031249999999999997
    ry_1_2    los_dt_1_2_1_1_2_0  -0.05412658773652741
    ry_1_2    los_dt_1_2_1_1_3_0  -0.0625
    ry_1_2    los_dt_1_2_1_1_4_0  -0.05412658773652742
    ry_1_2    los_dt_1_2_1_1_5_0  -0.031249999999999997
    ry_1_2    los_dt_1_2_1_1_7_0  0.031249999999999983
    ry_1_2    los_dt_1_2_1_1_8_0  0.0541265877365274
    ry_1_2    los_dt_1_2_1_1_9_0  0.0625
    ry_1_2    los_dt_1_2_1_1_10_0  0.05412658773652741
    ry_1_2    los_dt_1_2_1_1_11_0  0.03125000000000003
    ry_1_2    los_1_2_1_2_1_0  -0.49999999999999994
    ry_1_2    los_dt_1_2_1_2_1_0  -0.46874999999999994
    ry_1_2    los_1_2_1_2_2_0  -0.8660254037844386
    ry_1_2    los_dt_1_2_1_2_2_0  -0.8118988160479111
    ry_1_2    los_1_2_1_2_3_0  -1
    ry_1_2    los_dt_1_2_1_2_3_0  -0.9375
    ry_1_2    los_1_2_1_2_4_0  -0.8660254037844387
    ry_1_2    los_dt_1_2_1_2_4_0  -0.8118988160479113
    ry_1_2    los_1_2_1_2_5_0  -0.49999999999999994
    ry_1_2    los_dt_1_2_1_2_5_0  -0.46874999999999994
    ry_1_2    los_1_2_1_2_7_0  0.4999999999999997
    ry_1_2    los_dt_1_2_1_2_7_0  0.4687499999999997
    ry_1_2    los_1_2_1_2_8_0  0.8660254037844384
    ry_1_2    los_dt_1_2_1_2_8_0  0.811898816047911
    ry_1_2    los_1_2_1_2_9_0  1
    ry_1_2    los_dt_1_2_1_2_9_0  0.9375
    ry_1_2    los_1_2_1_2_10_0  0.8660254037844386
    ry_1_2    los_dt_1_2_1_2_10_0  0.8118988160479111
    ry_1_2    los_1_2_1_2_11_0  0.5000000000000004
    ry_1_2    los_dt_1_2_1_2_11_0  0.46875000000000044
    ry_1_2    los_dt_0_1_2_1_1_1  -0.031249999999999997
    ry_1_2    los_dt_0_1_2_1_2_1  -0.05412658773652741
    ry_1_2    los_dt_0_1_2_1_9_1  0.0625
    ry_1_2    los_dt_0_1_2_1_10_1  0.05412658773652741
    ry_1_2    los_dt_0_1_2_1_11_1  0.03125000000000003
    ry_1_2    los_dt_0_1_2_1_13_1  0.01293491194027446
    ry_1_2    los_0_1_2_2_1_1  -0.49999999999999994
    ry_1_2    los_dt_0_1_2_2_1_1  -0.46874999999999994
    ry_1_2    los_0_1_2_2_2_1  -0.8660254037844386
    ry_1_2    los_dt_0_1_2_2_2_1  -0.8118988160479111
    ry_1_2    los_0_1_2_2_9_1  1
    ry_1_2    los_dt_0_1_2_2_9_1  0.9375
    ry_1_2    los_0_1_2_2_10_1  0.8660254037844386
    ry_1_2    los_dt_0_1_2_2_10_1  0.8118988160479111
    ry_1_2    los_0_1_2_2_11_1  0.5000000000000004
    ry_1_2    los_dt_0_1_2_2_11_1  0.46875000000000044
    ry_1_2    los_0_1_2_2_13_1  0.20695859104439135
    ry_1_2    los_dt_0_1_2_2_13_1  0.1940236791041169
    ry_1_2    los_dt_1_2_2_1_1_0  -0.031249999999999997
    ry_1_2    los_dt_1_2_2_1_2_0  -0.05412658773652741
    ry_1_2    los_dt_1_2_2_1_5_0  -0.031249999999999997
    ry_1_2    los_dt_1_2_2_1_7_0  0.031249999999999983
    ry_1_2    los_dt_1_2_2_1_8_0  0.0541265877365274
    ry_1_2    los_dt_1_2_2_1_9_0  0.0625
    ry_1_2    los_dt_1_2_2_1_10_0  0.05412658773652741
    ry_1_2    los_dt_1_2_2_1_11_0  0.03125000000000003
    ry_1_2    los_dt_1_2_2_1_12_0  0.06174497039926414
    ry_1_2    los_dt_1_2_2_1_13_0  0.01293491194027446
    ry_1_2    los_dt_1_2_2_1_14_0  -0.06048890667426699
    ry_1_2    los_dt_1_2_2_1_15_0  -0.012875655065615112
    ry_1_2    los_1_2_2_2_1_0  -0.49999999999999994
    ry_1_2    los_dt_1_2_2_2_1_0  -0.46874999999999994
    ry_1_2    los_1_2_2_2_2_0  -0.8660254037844386
    ry_1_2    los_dt_1_2_2_2_2_0  -0.8118988160479111
    ry_1_2    los_1_2_2_2_5_0  -0.49999999999999994
    ry_1_2    los_dt_1_2_2_2_5_0  -0.46874999999999994
    ry_1_2    los_1_2_2_2_7_0  0.4999999999999997
    ry_1_2    los_dt_1_2_2_2_7_0  0.4687499999999997
    ry_1_2    los_1_2_2_2_8_0  0.8660254037844384
    ry_1_2    los_dt_1_2_2_2_8_0  0.811898816047911
    ry_1_2    los_1_2_2_2_9_0  1
    ry_1_2    los_dt_1_2_2_2_9_0  0.9375
    ry_1_2    los_1_2_2_2_10_0  0.8660254037844386
    ry_1_2    los_dt_1_2_2_2_10_0  0.8118988160479111
    ry_1_2    los_1_2_2_2_11_0  0.5000000000000004
    ry_1_2    los_dt_1_2_2_2_11_0  0.46875000000000044
    ry_1_2    los_1_2_2_2_12_0  0.9879195263882262
    ry_1_2    los_dt_1_2_2_2_12_0  0.926174555988962
    ry_1_2    los_1_2_2_2_13_0  0.20695859104439135
    ry_1_2    los_dt_1_2_2_2_13_0  0.1940236791041169
    ry_1_2    los_1_2_2_2_14_0  -0.9678225067882719
    ry_1_2    los_dt_1_2_2_2_14_0  -0.9073336001140049
    ry_1_2    los_1_2_2_2_15_0  -0.2060104810498418
    ry_1_2    los_dt_1_2_2_2_15_0  -0.19313482598422668
    ry_1_2    front_0_1_2_0_0  -0.8660254037844387
    ry_1_2    front_0_1_2_1_0  -1
    ry_1_2    front_0_1_2_2_0  -0.8660254037844387
    ry_1_2    front_0_1_2_3_0  -0.49999999999999994
    ry_1_2    front_0_1_2_5_0  0.5000000000000002
    ry_1_2    front_0_1_2_6_0  0.8660254037844387
    ry_1_2    front_0_1_2_7_0  1
    ry_1_2    front_0_1_2_8_0  0.8660254037844387
    ry_1_2    front_0_1_2_9_0  0.5000000000000004
    ry_1_2    front_0_1_2_11_0  -0.4999999999999994
    ry_1_2    front_0_1_2_0_1  -0.3826834323650898
    ry_1_2    front_0_1_2_1_1  0.13052619222005132
    ry_1_2    front_0_1_2_2_1  0.6087614290087208
    ry_1_2    front_0_1_2_3_1  0.9238795325112868
    ry_1_2    front_0_1_2_4_1  0.9914448613738104
    ry_1_2    front_0_1_2_5_1  0.7933533402912349
    ry_1_2    front_0_1_2_6_1  0.3826834323650895
    ry_1_2    front_0_1_2_7_1  -0.13052619222005124
    ry_1_2    front_0_1_2_8_1  -0.6087614290087202
    ry_1_2    front_0_1_2_9_1  -0.9238795325112866
    ry_1_2    front_0_1_2_10_1  -0.9914448613738104
    ry_1_2    front_0_1_2_11_1  -0.7933533402912357
    ry_1_2    front_0_1_2_0_2  -0.13052619222005132
    ry_1_2    front_0_1_2_1_2  0.3826834323650898
    ry_1_2    front_0_1_2_2_2  0.7933533402912352
    ry_1_2    front_0_1_2_3_2  0.9914448613738104
    ry_1_2    front_0_1_2_4_2  0.9238795325112867
    ry_1_2    front_0_1_2_5_2  0.6087614290087207
    ry_1_2    front_0_1_2_6_2  0.13052619222005152
    ry_1_2    front_0_1_2_7_2  -0.38268343236509
    ry_1_2    front_0_1_2_8_2  -0.7933533402912349
    ry_1_2    front_0_1_2_9_2  -0.9914448613738103
    ry_1_2    front_0_1_2_10_2  -0.9238795325112868
    ry_1_2    front_0_1_2_11_2  -0.6087614290087212
    ry_1_2    front_0_1_2_0_3  0.13052619222005132
    ry_1_2    front_0_1_2_1_3  0.6087614290087208
    ry_1_2    front_0_1_2_2_3  0.9238795325112867
    ry_1_2    front_0_1_2_3_3  0.9914448613738104
    ry_1_2    front_0_1_2_4_3  0.7933533402912353
    ry_1_2    front_0_1_2_5_3  0.3826834323650895
    ry_1_2    front_0_1_2_6_3  -0.13052619222005124
    ry_1_2    front_0_1_2_7_3  -0.6087614290087202
    ry_1_2    front_0_1_2_8_3  -0.9238795325112867
    ry_1_2    front_0_1_2_9_3  -0.9914448613738104
    ry_1_2    front_0_1_2_10_3  -0.7933533402912353
    ry_1_2    front_0_1_2_11_3  -0.3826834323650902
    ry_1_2    front_0_1_2_0_4  0.38268343236508984
    ry_1_2    front_0_1_2_1_4  0.7933533402912352
    ry_1_2    front_0_1_2_2_4  0.9914448613738104
    ry_1_2    front_0_1_2_3_4  0.9238795325112864
    ry_1_2    front_0_1_2_4_4  0.6087614290087207
    ry_1_2    front_0_1_2_5_4  0.13052619222005152
    ry_1_2    front_0_1_2_6_4  -0.38268343236509017
    ry_1_2    front_0_1_2_7_4  -0.7933533402912349
    ry_1_2    front_0_1_2_8_4  -0.9914448613738106
    ry_1_2    front_0_1_2_9_4  -0.9238795325112871
    ry_1_2    front_0_1_2_10_4  -0.6087614290087211
    ry_1_2    front_0_1_2_11_4  -0.13052619222005268
    ry_1_2    front_0_1_2_0_5  0.8660254037844387
    ry_1_2    front_0_1_2_1_5  0.5000000000000001
    ry_1_2    front_0_1_2_3_5  -0.5000000000000002
    ry_1_2    front_0_1_2_4_5  -0.8660254037844384
    ry_1_2    front_0_1_2_5_5  -1
    ry_1_2    front_0_1_2_6_5  -0.8660254037844386
    ry_1_2    front_0_1_2_7_5  -0.5000000000000004
    ry_1_2    front_0_1_2_9_5  0.4999999999999994
    ry_1_2    front_0_1_2_10_5  0.8660254037844384
    ry_1_2    front_0_1_2_11_5  1
    ry_1_2    seg_1_0_1_0_1  1
    ry_1_2    seg_1_0_2_0_0  1
    ry_1_2    seg_1_1_1_0_1  1
    ry_1_2    seg_1_1_1_2_1  -1
    ry_1_2    seg_1_1_2_0_0  1
    ry_1_2    seg_1_1_2_2_0  -1
    ry_1_2    seg_1_2_1_0_1  0.9879195263882262
    ry_1_2    seg_1_2_1_1_1  1
    ry_1_2    seg_1_2_1_2_1  0.20695859104439118
    ry_1_2    seg_1_2_1_4_1  -0.9678225067882719
    ry_1_2    seg_1_2_2_0_0  0.9879195263882262
    ry_1_2    seg_1_2_2_1_0  1
    ry_1_2    seg_1_2_2_2_0  0.20695859104439118
    ry_1_2    seg_1_2_2_4_0  -0.9678225067882719
    ry_1_2    sweep_0_1_1_yp_2  1
    ry_1_2    sweep_0_1_1_yn_2  -1
    ry_1_2    sweep_1_2_1_yp_2  -1
    ry_1_2    sweep_1_2_1_yn_2  1
    ry_1_2    sweep_0_1_2_yp_0  1
    ry_1_2    sweep_0_1_2_yp_1  1
    ry_1_2    sweep_0_1_2_yn_0  -1
    ry_1_2    sweep_0_1_2_yn_1  -1
    ry_1_2    sweep_1_2_2_yp_0  -1
    ry_1_2    sweep_1_2_2_yp_1  -1
    ry_1_2    sweep_1_2_2_yn_0  1
    ry_1_2    sweep_1_2_2_yn_1  1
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
    rx_1_3    cone_0_1_3_0_0  -0.4999999999999998
    rx_1_3    cone_0_1_3_0_1  0.9238795325112872
    rx_1_3    cone_0_1_3_0_5  -0.4999999999999998
    rx_1_3    cone_0_1_3_1_5  -0.8660254037844385
    rx_1_3    cone_0_1_3_2_0  0.4999999999999999
    rx_1_3    cone_0_1_3_2_5  -1
    rx_1_3    cone_0_1_3_3_0  0.8660254037844387
    rx_1_3    cone_0_1_3_3_5  -0.8660254037844385
    rx_1_3    cone_0_1_3_4_0  1
    rx_1_3    cone_0_1_3_4_5  -0.5000000000000003
    rx_1_3    cone_0_1_3_5_0  0.8660254037844384
    rx_1_3    cone_0_1_3_5_3  -0.9238795325112863
    rx_1_3    cone_0_1_3_5_4  -0.9914448613738107
    rx_1_3    cone_0_1_3_6_0  0.4999999999999998
    rx_1_3    cone_0_1_3_6_1  -0.9238795325112864
    rx_1_3    cone_0_1_3_6_2  -0.9914448613738106
    rx_1_3    cone_0_1_3_6_3  -0.9914448613738105
    rx_1_3    cone_0_1_3_6_4  -0.9238795325112864
    rx_1_3    cone_0_1_3_6_5  0.5000000000000002
    rx_1_3    cone_0_1_3_7_1  -0.9914448613738103
    rx_1_3    cone_0_1_3_7_2  -0.9238795325112867
    rx_1_3    cone_0_1_3_7_3  -0.793353340291236
    rx_1_3    cone_0_1_3_7_4  -0.6087614290087191
    rx_1_3    cone_0_1_3_7_5  0.8660254037844384
    rx_1_3    cone_0_1_3_8_0  -0.4999999999999998
    rx_1_3    cone_0_1_3_8_1  -0.793353340291236
    rx_1_3    cone_0_1_3_8_2  -0.6087614290087194
    rx_1_3    cone_0_1_3_8_3  -0.3826834323650912
    rx_1_3    cone_0_1_3_8_4  -0.13052619222005
    rx_1_3    cone_0_1_3_8_5  1
    rx_1_3    cone_0_1_3_9_0  -0.8660254037844384
    rx_1_3    cone_0_1_3_9_1  -0.3826834323650911
    rx_1_3    cone_0_1_3_9_2  -0.13052619222005146
    rx_1_3    cone_0_1_3_9_3  0.13052619222005224
    rx_1_3    cone_0_1_3_9_4  0.38268343236508773
    rx_1_3    cone_0_1_3_9_5  0.8660254037844389
    rx_1_3    cone_0_1_3_10_0  -1
    rx_1_3    cone_0_1_3_10_1  0.13052619222005038
    rx_1_3    cone_0_1_3_10_2  0.3826834323650908
    rx_1_3    cone_0_1_3_10_3  0.6087614290087194
    rx_1_3    cone_0_1_3_10_4  0.7933533402912352
    rx_1_3    cone_0_1_3_10_5  0.5000000000000006
    rx_1_3    cone_0_1_3_11_0  -0.8660254037844389
    rx_1_3    cone_0_1_3_11_1  0.6087614290087217
    rx_1_3    cone_0_1_3_11_2  0.7933533402912338
    rx_1_3    cone_0_1_3_11_3  0.9238795325112863
    rx_1_3    cone_1_2_3_0_0  0.4999999999999998
    rx_1_3    cone_1_2_3_0_1  -0.9238795325112872
    rx_1_3    cone_1_2_3_0_2  -0.9914448613738103
    rx_1_3    cone_1_2_3_0_3  -0.9914448613738105
    rx_1_3    cone_1_2_3_0_4  -0.9238795325112862
    rx_1_3    cone_1_2_3_0_5  0.4999999999999998
    rx_1_3    cone_1_2_3_1_1  -0.9914448613738104
    rx_1_3    cone_1_2_3_1_2  -0.9238795325112868
    rx_1_3    cone_1_2_3_1_3  -0.7933533402912355
    rx_1_3    cone_1_2_3_1_4  -0.60876142900872
    rx_1_3    cone_1_2_3_1_5  0.8660254037844385
    rx_1_3    cone_1_2_3_2_0  -0.4999999999999999
    rx_1_3    cone_1_2_3_2_1  -0.7933533402912355
    rx_1_3    cone_1_2_3_2_2  -0.6087614290087204
    rx_1_3    cone_1_2_3_2_3  -0.38268343236509
    rx_1_3    cone_1_2_3_2_4  -0.13052619222005055
    rx_1_3    cone_1_2_3_2_5  1
    rx_1_3    cone_1_2_3_3_0  -0.8660254037844387
    rx_1_3    cone_1_2_3_3_1  -0.3826834323650899
    rx_1_3    cone_1_2_3_3_2  -0.13052619222005074
    rx_1_3    cone_1_2_3_3_3  0.1305261922200512
    rx_1_3    cone_1_2_3_3_4  0.3826834323650898
    rx_1_3    cone_1_2_3_3_5  0.8660254037844385
    rx_1_3    cone_1_2_3_4_0  -1
    rx_1_3    cone_1_2_3_4_1  0.13052619222005235
    rx_1_3    cone_1_2_3_4_2  0.3826834323650897
    rx_1_3    cone_1_2_3_4_3  0.6087614290087208
    rx_1_3    cone_1_2_3_4_4  0.793353340291235
    rx_1_3    cone_1_2_3_4_5  0.5000000000000003
    rx_1_3    cone_1_2_3_5_0  -0.8660254037844384
    rx_1_3    cone_1_2_3_5_1  0.6087614290087211
    rx_1_3    cone_1_2_3_5_2  0.7933533402912353
    rx_1_3    cone_1_2_3_5_3  0.9238795325112863
    rx_1_3    cone_1_2_3_5_4  0.9914448613738107
    rx_1_3    cone_1_2_3_6_0  -0.4999999999999998
    rx_1_3    cone_1_2_3_6_1  0.9238795325112864
    rx_1_3    cone_1_2_3_6_2  0.9914448613738106
    rx_1_3    cone_1_2_3_6_3  0.9914448613738105
    rx_1_3    cone_1_2_3_6_4  0.9238795325112864
    rx_1_3    cone_1_2_3_6_5  -0.5000000000000002
    rx_1_3    cone_1_2_3_7_1  0.9914448613738103
    rx_1_3    cone_1_2_3_7_2  0.9238795325112867
    rx_1_3    cone_1_2_3_7_3  0.793353340291236
    rx_1_3    cone_1_2_3_7_4  0.6087614290087191
    rx_1_3    cone_1_2_3_7_5  -0.8660254037844384
    rx_1_3    cone_1_2_3_8_0  0.4999999999999998
    rx_1_3    cone_1_2_3_8_1  0.793353340291236
    rx_1_3    cone_1_2_3_8_2  0.6087614290087194
    rx_1_3    cone_1_2_3_8_3  0.3826834323650912
    rx_1_3    cone_1_2_3_8_4  0.13052619222005
    rx_1_3    cone_1_2_3_8_5  -1
    rx_1_3    cone_1_2_3_9_0  0.8660254037844384
    rx_1_3    cone_1_2_3_9_1  0.3826834323650911
    rx_1_3    cone_1_2_3_9_2  0.13052619222005146
    rx_1_3    cone_1_2_3_9_3  -0.13052619222005224
    rx_1_3    cone_1_2_3_9_4  -0.38268343236508773
    rx_1_3    cone_1_2_3_9_5  -0.8660254037844389
    rx_1_3    cone_1_2_3_10_0  1
    rx_1_3    cone_1_2_3_10_1  -0.13052619222005038
    rx_1_3    cone_1_2_3_10_2  -0.3826834323650908
    rx_1_3    cone_1_2_3_10_3  -0.6087614290087194
    rx_1_3    cone_1_2_3_10_4  -0.7933533402912352
    rx_1_3    cone_1_2_3_10_5  -0.5000000000000006
    rx_1_3    cone_1_2_3_11_0  0.8660254037844389
    rx_1_3    cone_1_2_3_11_1  -0.6087614290087217
    rx_1_3    cone_1_2_3_11_2  -0.7933533402912338
    rx_1_3    cone_1_2_3_11_3  -0.9238795325112863
    rx_1_3    cone_1_2_3_11_4  -0.9914448613738105
    rx_1_3    cone_dt_1_2_2_0_0  0.031249999999999997
    rx_1_3    cone_dt_1_2_2_0_1  -0.05774247078195543
    rx_1_3    cone_dt_1_2_2_0_2  -0.06196530383586315
    rx_1_3    cone_dt_1_2_2_0_3  -0.06196530383586316
    rx_1_3    cone_dt_1_2_2_0_4  -0.05774247078195542
    rx_1_3    cone_dt_1_2_2_0_5  0.031249999999999997
    rx_1_3    cone_dt_1_2_2_1_1  -0.06196530383586315
    rx_1_3    cone_dt_1_2_2_1_2  -0.05774247078195543
    rx_1_3    cone_dt_1_2_2_1_3  -0.0495845837682022
    rx_1_3    cone_dt_1_2_2_1_4  -0.03804758931304505
    rx_1_3    cone_dt_1_2_2_1_5  0.05412658773652741
    rx_1_3    cone_dt_1_2_2_2_0  -0.031249999999999997
    rx_1_3    cone_dt_1_2_2_2_1  -0.0495845837682022
    rx_1_3    cone_dt_1_2_2_2_2  -0.03804758931304505
    rx_1_3    cone_dt_1_2_2_2_3  -0.023917714522818115
    rx_1_3    cone_dt_1_2_2_2_4  -0.008157887013753242
    rx_1_3    cone_dt_1_2_2_2_5  0.0625
    rx_1_3    cone_dt_1_2_2_3_0  -0.05412658773652742
    rx_1_3    cone_dt_1_2_2_3_1  -0.02391771452281811
    rx_1_3    cone_dt_1_2_2_3_2  -0.008157887013753211
    rx_1_3    cone_dt_1_2_2_3_3  0.008157887013753203
    rx_1_3    cone_dt_1_2_2_3_4  0.023917714522818156
    rx_1_3    cone_dt_1_2_2_3_5  0.0541265877365274
    rx_1_3    cone_dt_1_2_2_4_0  -0.0625
    rx_1_3    cone_dt_1_2_2_4_1  0.00815788701375321
    rx_1_3    cone_dt_1_2_2_4_2  0.023917714522818115
    rx_1_3    cone_dt_1_2_2_4_3  0.03804758931304503
    rx_1_3    cone_dt_1_2_2_4_4  0.04958458376820219
    rx_1_3    cone_dt_1_2_2_4_5  0.03125000000000002
    rx_1_3    cone_dt_1_2_2_5_0  -0.0541265877365274
    rx_1_3    cone_dt_1_2_2_5_1  0.038047589313045055
    rx_1_3    cone_dt_1_2_2_5_2  0.04958458376820219
    rx_1_3    cone_dt_1_2_2_5_3  0.05774247078195543
    rx_1_3    cone_dt_1_2_2_5_4  0.06196530383586316
    rx_1_3    cone_dt_1_2_2_6_0  -0.031249999999999997
    rx_1_3    cone_dt_1_2_2_6_1  0.05774247078195543
    rx_1_3    cone_dt_1_2_2_6_2  0.06196530383586316
    rx_1_3    cone_dt_1_2_2_6_3  0.06196530383586315
    rx_1_3    cone_dt_1_2_2_6_4  0.05774247078195542
    rx_1_3    cone_dt_1_2_2_6_5  -0.03125000000000001
    rx_1_3    cone_dt_1_2_2_7_1  0.06196530383586315
    rx_1_3    cone_dt_1_2_2_7_2  0.057742470781955414
    rx_1_3    cone_dt_1_2_2_7_3  0.049584583768202226
    rx_1_3    cone_dt_1_2_2_7_4  0.038047589313045055
    rx_1_3    cone_dt_1_2_2_7_5  -0.0541265877365274
    rx_1_3    cone_dt_1_2_2_8_0  0.031249999999999986
    rx_1_3    cone_dt_1_2_2_8_1  0.049584583768202226
    rx_1_3    cone_dt_1_2_2_8_2  0.038047589313045055
    rx_1_3    cone_dt_1_2_2_8_3  0.02391771452281812
    rx_1_3    cone_dt_1_2_2_8_4  0.00815788701375322
    rx_1_3    cone_dt_1_2_2_8_5  -0.0625
    rx_1_3    cone_dt_1_2_2_9_0  0.0541265877365274
    rx_1_3    cone_dt_1_2_2_9_1  0.023917714522818125
    rx_1_3    cone_dt_1_2_2_9_2  0.008157887013753265
    rx_1_3    cone_dt_1_2_2_9_3  -0.008157887013753216
    rx_1_3    cone_dt_1_2_2_9_4  -0.023917714522818052
    rx_1_3    cone_dt_1_2_2_9_5  -0.05412658773652744
    rx_1_3    cone_dt_1_2_2_10_0  0.0625
    rx_1_3    cone_dt_1_2_2_10_1  -0.008157887013753216
    rx_1_3    cone_dt_1_2_2_10_2  -0.023917714522818087
    rx_1_3    cone_dt_1_2_2_10_3  -0.038047589313045034
    rx_1_3    cone_dt_1_2_2_10_4  -0.04958458376820218
    rx_1_3    cone_dt_1_2_2_10_5  -0.03125000000000003
    rx_1_3    cone_dt_1_2_2_11_0  0.05412658773652744
    rx_1_3    cone_dt_1_2_2_11_1  -0.03804758931304499
    rx_1_3    cone_dt_1_2_2_11_2  -0.04958458376820216
    rx_1_3    cone_dt_1_2_2_11_3  -0.05774247078195542
    rx_1_3    cone_dt_1_2_2_11_4  -0.06196530383586314
    rx_1_3    los_dt_0_1_0_2_6_1  0.0625
    rx_1_3    los_dt_0_1_0_2_7_1  0.054126587736527426
    rx_1_3    los_dt_0_1_0_2_8_1  0.03125000000000003
    rx_1_3    los_0_1_0_3_6_1  1
    rx_1_3    los_0_1_0_3_7_1  0.8660254037844388
    rx_1_3    los_0_1_0_3_8_1  0.5000000000000004
    rx_1_3    los_dt_1_2_0_2_0_0  -0.0625
    rx_1_3    los_dt_1_2_0_2_1_0  -0.05412658773652742
    rx_1_3    los_dt_1_2_0_2_2_0  -0.03125000000000001
    rx_1_3    los_dt_1_2_0_2_4_0  0.031249999999999986
    rx_1_3    los_dt_1_2_0_2_5_0  0.05412658773652742
    rx_1_3    los_dt_1_2_0_2_6_0  0.0625
    rx_1_3    los_dt_1_2_0_2_7_0  0.054126587736527426
    rx_1_3    los_dt_1_2_0_2_8_0  0.03125000000000003
    rx_1_3    los_dt_1_2_0_2_10_0  -0.03125000000000001
    rx_1_3    los_dt_1_2_0_2_11_0  -0.0541265877365274
    rx_1_3    los_1_2_0_3_0_0  -1
    rx_1_3    los_1_2_0_3_1_0  -0.8660254037844387
    rx_1_3    los_1_2_0_3_2_0  -0.5000000000000001
    rx_1_3    los_1_2_0_3_4_0  0.4999999999999998
    rx_1_3    los_1_2_0_3_5_0  0.8660254037844387
    rx_1_3    los_1_2_0_3_6_0  1
    rx_1_3    los_1_2_0_3_7_0  0.8660254037844388
    rx_1_3    los_1_2_0_3_8_0  0.5000000000000004
    rx_1_3    los_1_2_0_3_10_0  -0.5000000000000001
    rx_1_3    los_1_2_0_3_11_0  -0.8660254037844384
    rx_1_3    los_dt_0_1_1_2_0_1  -0.0625
    rx_1_3    los_dt_0_1_1_2_1_1  -0.05412658773652742
    rx_1_3    los_dt_0_1_1_2_2_1  -0.03125000000000001
    rx_1_3    los_dt_0_1_1_2_4_1  0.031249999999999986
    rx_1_3    los_dt_0_1_1_2_11_1  -0.0541265877365274
    rx_1_3    los_0_1_1_3_0_1  -1
    rx_1_3    los_0_1_1_3_1_1  -0.8660254037844387
    rx_1_3    los_0_1_1_3_2_1  -0.5000000000000001
    rx_1_3    los_0_1_1_3_4_1  0.4999999999999998
    rx_1_3    los_0_1_1_3_11_1  -0.8660254037844384
    rx_1_3    los_dt_1_2_1_2_0_0  -0.0625
    rx_1_3    los_dt_1_2_1_2_1_0  -0.05412658773652742
    rx_1_3    los_dt_1_2_1_2_2_0  -0.03125000000000001
    rx_1_3    los_dt_1_2_1_2_4_0  0.031249999999999986
    rx_1_3    los_dt_1_2_1_2_5_0  0.05412658773652742
    rx_1_3    los_dt_1_2_1_2_6_0  0.0625
    rx_1_3    los_dt_1_2_1_2_7_0  0.054126587736527426
    rx_1_3    los_dt_1_2_1_2_8_0  0.03125000000000003
    rx_1_3    los_dt_1_2_1_2_10_0  -0.03125000000000001
    rx_1_3    los_dt_1_2_1_2_11_0  -0.0541265877365274
    rx_1_3    los_1_2_1_3_0_0  -1
    rx_1_3    los_1_2_1_3_1_0  -0.8660254037844387
    rx_1_3    los_1_2_1_3_2_0  -0.5000000000000001
    rx_1_3    los_1_2_1_3_4_0  0.4999999999999998
    rx_1_3    los_1_2_1_3_5_0  0.8660254037844387
    rx_1_3    los_1_2_1_3_6_0  1
    rx_1_3    los_1_2_1_3_7_0  0.8660254037844388
    rx_1_3    los_1_2_1_3_8_0  0.5000000000000004
    rx_1_3    los_1_2_1_3_10_0  -0.5000000000000001
    rx_1_3    los_1_2_1_3_11_0  -0.8660254037844384
    rx_1_3    los_dt_0_1_2_2_0_1  -0.0625
    rx_1_3    los_dt_0_1_2_2_1_1  -0.05412658773652742
    rx_1_3    los_dt_0_1_2_2_2_1  -0.03125000000000001
    rx_1_3    los_dt_0_1_2_2_10_1  -0.03125000000000001
    rx_1_3    los_dt_0_1_2_2_11_1  -0.0541265877365274
    rx_1_3    los_dt_0_1_2_2_13_1  -0.06114685644493382
    rx_1_3    los_0_1_2_3_0_1  -1
    rx_1_3    los_0_1_2_3_1_1  -0.8660254037844387
    rx_1_3    los_0_1_2_3_2_1  -0.5000000000000001
    rx_1_3    los_0_1_2_3_10_1  -0.5000000000000001
    rx_1_3    los_0_1_2_3_11_1  -0.8660254037844384
    rx_1_3    los_0_1_2_3_13_1  -0.9783497031189411
    rx_1_3    los_dt_1_2_2_2_0_0  -0.0625
    rx_1_3    los_dt_1_2_2_2_1_0  -0.05412658773652742
    rx_1_3    los_dt_1_2_2_2_2_0  -0.03125000000000001
    rx_1_3    los_dt_1_2_2_2_5_0  0.05412658773652742
    rx_1_3    los_dt_1_2_2_2_6_0  0.0625
    rx_1_3    los_dt_1_2_2_2_7_0  0.054126587736527426
    rx_1_3    los_dt_1_2_2_2_8_0  0.03125000000000003
    rx_1_3    los_dt_1_2_2_2_10_0  -0.03125000000000001
    rx_1_3    los_dt_1_2_2_2_11_0  -0.0541265877365274
    rx_1_3    los_dt_1_2_2_2_12_0  0.009685485552825756
    rx_1_3    los_dt_1_2_2_2_13_0  -0.06114685644493382
    rx_1_3    los_dt_1_2_2_2_14_0  -0.01572711573530946
    rx_1_3    los_dt_1_2_2_2_15_0  0.061159361561671816
    rx_1_3    los_1_2_2_3_0_0  -1
    rx_1_3    los_1_2_2_3_1_0  -0.8660254037844387
    rx_1_3    los_1_2_2_3_2_0  -0.5000000000000001
    rx_1_3    los_1_2_2_3_5_0  0.8660254037844387
    rx_1_3    los_1_2_2_3_6_0  1
    rx_1_3    los_1_2_2_3_7_0  0.8660254037844388
    rx_1_3    los_1_2_2_3_8_0  0.5000000000000004
    rx_1_3    los_1_2_2_3_10_0  -0.5000000000000001
    rx_1_3    los_1_2_2_3_11_0  -0.8660254037844384
    rx_1_3    los_1_2_2_3_12_0  0.1549677688452121
    rx_1_3    los_1_2_2_3_13_0  -0.9783497031189411
    rx_1_3    los_1_2_2_3_14_0  -0.25163385176495134
    rx_1_3    los_1_2_2_3_15_0  0.978549784986749
    rx_1_3    front_0_1_3_0_0  -0.49999999999999994
    rx_1_3    front_0_1_3_2_0  0.49999999999999994
    rx_1_3    front_0_1_3_3_0  0.8660254037844387
    rx_1_3    front_0_1_3_4_0  1
    rx_1_3    front_0_1_3_5_0  0.8660254037844384
    rx_1_3    front_0_1_3_6_0  0.49999999999999994
    rx_1_3    front_0_1_3_8_0  -0.4999999999999998
    rx_1_3    front_0_1_3_9_0  -0.8660254037844384
    rx_1_3    front_0_1_3_10_0  -1
    rx_1_3    front_0_1_3_11_0  -0.866025403784439
    rx_1_3    front_0_1_3_0_1  0.9238795325112868
    rx_1_3    front_0_1_3_1_1  0.9914448613738104
    rx_1_3    front_0_1_3_2_1  0.7933533402912352
    rx_1_3    front_0_1_3_3_1  0.3826834323650898
    rx_1_3    front_0_1_3_4_1  -0.13052619222005135
    rx_1_3    front_0_1_3_5_1  -0.6087614290087209
    rx_1_3    front_0_1_3_6_1  -0.9238795325112868
    rx_1_3    front_0_1_3_7_1  -0.9914448613738104
    rx_1_3    front_0_1_3_8_1  -0.7933533402912356
    rx_1_3    front_0_1_3_9_1  -0.38268343236509
    rx_1_3    front_0_1_3_10_1  0.13052619222005146
    rx_1_3    front_0_1_3_11_1  0.6087614290087199
    rx_1_3    front_0_1_3_0_2  0.9914448613738104
    rx_1_3    front_0_1_3_1_2  0.9238795325112868
    rx_1_3    front_0_1_3_2_2  0.6087614290087208
    rx_1_3    front_0_1_3_3_2  0.13052619222005138
    rx_1_3    front_0_1_3_4_2  -0.38268343236508984
    rx_1_3    front_0_1_3_5_2  -0.793353340291235
    rx_1_3    front_0_1_3_6_2  -0.9914448613738106
    rx_1_3    front_0_1_3_7_2  -0.9238795325112866
    rx_1_3    front_0_1_3_8_2  -0.6087614290087209
    rx_1_3    front_0_1_3_9_2  -0.13052619222005224
    rx_1_3    front_0_1_3_10_2  0.3826834323650894
    rx_1_3    front_0_1_3_11_2  0.7933533402912346
    rx_1_3    front_0_1_3_0_3  0.9914448613738106
    rx_1_3    front_0_1_3_1_3  0.7933533402912352
    rx_1_3    front_0_1_3_2_3  0.38268343236508984
    rx_1_3    front_0_1_3_3_3  -0.13052619222005124
    rx_1_3    front_0_1_3_4_3  -0.6087614290087204
    rx_1_3    front_0_1_3_5_3  -0.9238795325112868
    rx_1_3    front_0_1_3_6_3  -0.9914448613738104
    rx_1_3    front_0_1_3_7_3  -0.7933533402912356
    rx_1_3    front_0_1_3_8_3  -0.3826834323650899
    rx_1_3    front_0_1_3_9_3  0.13052619222005146
    rx_1_3    front_0_1_3_10_3  0.6087614290087205
    rx_1_3    front_0_1_3_11_3  0.9238795325112867
    rx_1_3    front_0_1_3_0_4  0.9238795325112867
    rx_1_3    front_0_1_3_1_4  0.6087614290087208
    rx_1_3    front_0_1_3_2_4  0.13052619222005188
    rx_1_3    front_0_1_3_3_4  -0.3826834323650905
    rx_1_3    front_0_1_3_4_4  -0.793353340291235
    rx_1_3    front_0_1_3_5_4  -0.9914448613738106
    rx_1_3    front_0_1_3_6_4  -0.9238795325112867
    rx_1_3    front_0_1_3_7_4  -0.6087614290087209
    rx_1_3    front_0_1_3_8_4  -0.13052619222005152
    rx_1_3    front_0_1_3_9_4  0.38268343236508884
    rx_1_3    front_0_1_3_10_4  0.7933533402912348
    rx_1_3    front_0_1_3_11_4  0.9914448613738103
    rx_1_3    front_0_1_3_0_5  -0.49999999999999994
    rx_1_3    front_0_1_3_1_5  -0.8660254037844386
    rx_1_3    front_0_1_3_2_5  -1
    rx_1_3    front_0_1_3_3_5  -0.8660254037844384
    rx_1_3    front_0_1_3_4_5  -0.5000000000000003
    rx_1_3    front_0_1_3_6_5  0.5000000000000001
    rx_1_3    front_0_1_3_7_5  0.8660254037844384
    rx_1_3    front_0_1_3_8_5  1
    rx_1_3    front_0_1_3_9_5  0.866025403784439
    rx_1_3    front_0_1_3_10_5  0.5000000000000004
    rx_1_3    seg_1_0_2_1_1  -1
    rx_1_3    seg_1_0_2_3_1  1
    rx_1_3    seg_1_1_2_1_1  -1
    rx_1_3    seg_1_1_2_3_1  1
    rx_1_3    seg_1_2_2_0_1  0.1549677688452121
    rx_1_3    seg_1_2_2_2_1  -0.9783497031189413
    rx_1_3    seg_1_2_2_3_1  -1
    rx_1_3    seg_1_2_2_4_1  -0.25163385176495134
    rx_1_3    sweep_0_1_2_xp_2  1
    rx_1_3    sweep_0_1_2_xn_2  -1
    rx_1_3    sweep_1_2_2_xp_2  -1
    rx_1_3    sweep_1_2_2_xn_2  1
    ry_1_3    dy_def_1_2  -1
    ry_1_3    cone_0_1_3_0_0  -0.8660254037844387
    ry_1_3    cone_0_1_3_0_1  -0.38268343236508895
    ry_1_3    cone_0_1_3_0_5  0.8660254037844387
    ry_1_3    cone_0_1_3_1_0  -1
    ry_1_3    cone_0_1_3_1_5  0.5000000000000001
    ry_1_3    cone_0_1_3_2_0  -0.8660254037844387
    ry_1_3    cone_0_1_3_3_0  -0.4999999999999998
    ry_1_3    cone_0_1_3_3_5  -0.5000000000000003
    ry_1_3    cone_0_1_3_4_5  -0.8660254037844385
    ry_1_3    cone_0_1_3_5_0  0.5000000000000004
    ry_1_3    cone_0_1_3_5_3  0.38268343236509106
    ry_1_3    cone_0_1_3_5_4  0.1305261922200492
    ry_1_3    cone_0_1_3_5_5  -1
    ry_1_3    cone_0_1_3_6_0  0.8660254037844387
    ry_1_3    cone_0_1_3_6_1  0.3826834323650905
    ry_1_3    cone_0_1_3_6_2  0.1305261922200499
    ry_1_3    cone_0_1_3_6_3  -0.13052619222005132
    ry_1_3    cone_0_1_3_6_4  -0.3826834323650906
    ry_1_3    cone_0_1_3_6_5  -0.8660254037844386
    ry_1_3    cone_0_1_3_7_0  1
    ry_1_3    cone_0_1_3_7_1  -0.1305261922200525
    ry_1_3    cone_0_1_3_7_2  -0.3826834323650897
    ry_1_3    cone_0_1_3_7_3  -0.6087614290087194
    ry_1_3    cone_0_1_3_7_4  -0.7933533402912364
    ry_1_3    cone_0_1_3_7_5  -0.5000000000000006
    ry_1_3    cone_0_1_3_8_0  0.8660254037844387
    ry_1_3    cone_0_1_3_8_1  -0.6087614290087197
    ry_1_3    cone_0_1_3_8_2  -0.7933533402912362
    ry_1_3    cone_0_1_3_8_3  -0.9238795325112862
    ry_1_3    cone_0_1_3_8_4  -0.9914448613738106
    ry_1_3    cone_0_1_3_9_0  0.5000000000000006
    ry_1_3    cone_0_1_3_9_1  -0.9238795325112862
    ry_1_3    cone_0_1_3_9_2  -0.9914448613738105
    ry_1_3    cone_0_1_3_9_3  -0.9914448613738105
    ry_1_3    cone_0_1_3_9_4  -0.9238795325112876
    ry_1_3    cone_0_1_3_9_5  0.4999999999999994
    ry_1_3    cone_0_1_3_10_1  -0.9914448613738106
    ry_1_3    cone_0_1_3_10_2  -0.9238795325112864
    ry_1_3    cone_0_1_3_10_3  -0.7933533402912362
    ry_1_3    cone_0_1_3_10_4  -0.6087614290087204
    ry_1_3    cone_0_1_3_10_5  0.8660254037844384
    ry_1_3    cone_0_1_3_11_0  -0.4999999999999994
    ry_1_3    cone_0_1_3_11_1  -0.7933533402912344
    ry_1_3    cone_0_1_3_11_2  -0.6087614290087223
    ry_1_3    cone_0_1_3_11_3  -0.38268343236509084
    ry_1_3    cone_0_1_3_11_5  1
    ry_1_3    cone_1_2_3_0_0  0.8660254037844387
    ry_1_3    cone_1_2_3_0_1  0.38268343236508895
    ry_1_3    cone_1_2_3_0_2  0.13052619222005205
    ry_1_3    cone_1_2_3_0_3  -0.13052619222005113
    ry_1_3    cone_1_2_3_0_4  -0.382683432365091
    ry_1_3    cone_1_2_3_0_5  -0.8660254037844387
    ry_1_3    cone_1_2_3_1_0  1
    ry_1_3    cone_1_2_3_1_1  -0.13052619222005232
    ry_1_3    cone_1_2_3_1_2  -0.38268343236508967
    ry_1_3    cone_1_2_3_1_3  -0.6087614290087202
    ry_1_3    cone_1_2_3_1_4  -0.7933533402912356
    ry_1_3    cone_1_2_3_1_5  -0.5000000000000001
    ry_1_3    cone_1_2_3_2_0  0.8660254037844387
    ry_1_3    cone_1_2_3_2_1  -0.6087614290087201
    ry_1_3    cone_1_2_3_2_2  -0.7933533402912354
    ry_1_3    cone_1_2_3_2_3  -0.9238795325112866
    ry_1_3    cone_1_2_3_2_4  -0.9914448613738106
    ry_1_3    cone_1_2_3_3_0  0.4999999999999998
    ry_1_3    cone_1_2_3_3_1  -0.9238795325112867
    ry_1_3    cone_1_2_3_3_2  -0.9914448613738105
    ry_1_3    cone_1_2_3_3_3  -0.9914448613738105
    ry_1_3    cone_1_2_3_3_4  -0.9238795325112867
    ry_1_3    cone_1_2_3_3_5  0.5000000000000003
    ry_1_3    cone_1_2_3_4_1  -0.9914448613738104
    ry_1_3    cone_1_2_3_4_2  -0.9238795325112867
    ry_1_3    cone_1_2_3_4_3  -0.793353340291235
    ry_1_3    cone_1_2_3_4_4  -0.6087614290087209
    ry_1_3    cone_1_2_3_4_5  0.8660254037844385
    ry_1_3    cone_1_2_3_5_0  -0.5000000000000004
    ry_1_3    cone_1_2_3_5_1  -0.7933533402912348
    ry_1_3    cone_1_2_3_5_2  -0.6087614290087203
    ry_1_3    cone_1_2_3_5_3  -0.38268343236509106
    ry_1_3    cone_1_2_3_5_4  -0.1305261922200492
    ry_1_3    cone_1_2_3_5_5  1
    ry_1_3    cone_1_2_3_6_0  -0.8660254037844387
    ry_1_3    cone_1_2_3_6_1  -0.3826834323650905
    ry_1_3    cone_1_2_3_6_2  -0.1305261922200499
    ry_1_3    cone_1_2_3_6_3  0.13052619222005132
    ry_1_3    cone_1_2_3_6_4  0.3826834323650906
    ry_1_3    cone_1_2_3_6_5  0.8660254037844386
    ry_1_3    cone_1_2_3_7_0  -1
    ry_1_3    cone_1_2_3_7_1  0.1305261922200525
    ry_1_3    cone_1_2_3_7_2  0.3826834323650897
    ry_1_3    cone_1_2_3_7_3  0.6087614290087194
    ry_1_3    cone_1_2_3_7_4  0.7933533402912364
    ry_1_3    cone_1_2_3_7_5  0.5000000000000006
    ry_1_3    cone_1_2_3_8_0  -0.8660254037844387
    ry_1_3    cone_1_2_3_8_1  0.6087614290087197
    ry_1_3    cone_1_2_3_8_2  0.7933533402912362
    ry_1_3    cone_1_2_3_8_3  0.9238795325112862
    ry_1_3    cone_1_2_3_8_4  0.9914448613738106
    ry_1_3    cone_1_2_3_9_0  -0.5000000000000006
    ry_1_3    cone_1_2_3_9_1  0.9238795325112862
    ry_1_3    cone_1_2_3_9_2  0.9914448613738105
    ry_1_3    cone_1_2_3_9_3  0.9914448613738105
    ry_1_3    cone_1_2_3_9_4  0.9238795325112876
    ry_1_3    cone_1_2_3_9_5  -0.4999999999999994
    ry_1_3    cone_1_2_3_10_1  0.9914448613738106
    ry_1_3    cone_1_2_3_10_2  0.9238795325112864
    ry_1_3    cone_1_2_3_10_3  0.7933533402912362
    ry_1_3    cone_1_2_3_10_4  0.6087614290087204
    ry_1_3    cone_1_2_3_10_5  -0.8660254037844384
    ry_1_3    cone_1_2_3_11_0  0.4999999999999994
    ry_1_3    cone_1_2_3_11_1  0.7933533402912344
    ry_1_3    cone_1_2_3_11_2  0.6087614290087223
    ry_1_3    cone_1_2_3_11_3  0.38268343236509084
    ry_1_3    cone_1_2_3_11_4  0.13052619222005102
    ry_1_3    cone_1_2_3_11_5  -1
    ry_1_3    cone_dt_1_2_2_0_0  0.05412658773652742
    ry_1_3    cone_dt_1_2_2_0_1  0.02391771452281811
    ry_1_3    cone_dt_1_2_2_0_2  0.008157887013753208
    ry_1_3    cone_dt_1_2_2_0_3  -0.008157887013753208
    ry_1_3    cone_dt_1_2_2_0_4  -0.023917714522818115
    ry_1_3    cone_dt_1_2_2_0_5  -0.05412658773652742
    ry_1_3    cone_dt_1_2_2_1_0  0.0625
    ry_1_3    cone_dt_1_2_2_1_1  -0.008157887013753208
    ry_1_3    cone_dt_1_2_2_1_2  -0.02391771452281811
    ry_1_3    cone_dt_1_2_2_1_3  -0.03804758931304505
    ry_1_3    cone_dt_1_2_2_1_4  -0.0495845837682022
    ry_1_3    cone_dt_1_2_2_1_5  -0.03125000000000001
    ry_1_3    cone_dt_1_2_2_2_0  0.05412658773652742
    ry_1_3    cone_dt_1_2_2_2_1  -0.03804758931304505
    ry_1_3    cone_dt_1_2_2_2_2  -0.0495845837682022
    ry_1_3    cone_dt_1_2_2_2_3  -0.05774247078195542
    ry_1_3    cone_dt_1_2_2_2_4  -0.06196530383586315
    ry_1_3    cone_dt_1_2_2_3_0  0.031249999999999997
    ry_1_3    cone_dt_1_2_2_3_1  -0.05774247078195543
    ry_1_3    cone_dt_1_2_2_3_2  -0.06196530383586315
    ry_1_3    cone_dt_1_2_2_3_3  -0.06196530383586315
    ry_1_3    cone_dt_1_2_2_3_4  -0.0577424707819554
    ry_1_3    cone_dt_1_2_2_3_5  0.031250000000000014
    ry_1_3    cone_dt_1_2_2_4_1  -0.06196530383586315
    ry_1_3    cone_dt_1_2_2_4_2  -0.05774247078195542
    ry_1_3    cone_dt_1_2_2_4_3  -0.049584583768202205
    ry_1_3    cone_dt_1_2_2_4_4  -0.03804758931304504
    ry_1_3    cone_dt_1_2_2_4_5  0.0541265877365274
    ry_1_3    cone_dt_1_2_2_5_0  -0.031250000000000014
    ry_1_3    cone_dt_1_2_2_5_1  -0.049584583768202184
    ry_1_3    cone_dt_1_2_2_5_2  -0.03804758931304504
    ry_1_3    cone_dt_1_2_2_5_3  -0.023917714522818094
    ry_1_3    cone_dt_1_2_2_5_4  -0.00815788701375322
    ry_1_3    cone_dt_1_2_2_5_5  0.0625
    ry_1_3    cone_dt_1_2_2_6_0  -0.05412658773652742
    ry_1_3    cone_dt_1_2_2_6_1  -0.023917714522818094
    ry_1_3    cone_dt_1_2_2_6_2  -0.00815788701375322
    ry_1_3    cone_dt_1_2_2_6_3  0.008157887013753203
    ry_1_3    cone_dt_1_2_2_6_4  0.023917714522818136
    ry_1_3    cone_dt_1_2_2_6_5  0.05412658773652741
    ry_1_3    cone_dt_1_2_2_7_0  -0.0625
    ry_1_3    cone_dt_1_2_2_7_1  0.008157887013753203
    ry_1_3    cone_dt_1_2_2_7_2  0.023917714522818125
    ry_1_3    cone_dt_1_2_2_7_3  0.03804758931304501
    ry_1_3    cone_dt_1_2_2_7_4  0.049584583768202184
    ry_1_3    cone_dt_1_2_2_7_5  0.03125000000000003
    ry_1_3    cone_dt_1_2_2_8_0  -0.05412658773652742
    ry_1_3    cone_dt_1_2_2_8_1  0.03804758931304501
    ry_1_3    cone_dt_1_2_2_8_2  0.049584583768202184
    ry_1_3    cone_dt_1_2_2_8_3  0.05774247078195542
    ry_1_3    cone_dt_1_2_2_8_4  0.06196530383586316
    ry_1_3    cone_dt_1_2_2_9_0  -0.03125000000000003
    ry_1_3    cone_dt_1_2_2_9_1  0.057742470781955414
    ry_1_3    cone_dt_1_2_2_9_2  0.06196530383586314
    ry_1_3    cone_dt_1_2_2_9_3  0.06196530383586315
    ry_1_3    cone_dt_1_2_2_9_4  0.05774247078195544
    ry_1_3    cone_dt_1_2_2_9_5  -0.031249999999999962
    ry_1_3    cone_dt_1_2_2_10_1  0.06196530383586315
    ry_1_3    cone_dt_1_2_2_10_2  0.05774247078195543
    ry_1_3    cone_dt_1_2_2_10_3  0.049584583768202205
    ry_1_3    cone_dt_1_2_2_10_4  0.03804758931304507
    ry_1_3    cone_dt_1_2_2_10_5  -0.0541265877365274
    ry_1_3    cone_dt_1_2_2_11_0  0.031249999999999962
    ry_1_3    cone_dt_1_2_2_11_1  0.04958458376820223
    ry_1_3    cone_dt_1_2_2_11_2  0.038047589313045076
    ry_1_3    cone_dt_1_2_2_11_3  0.02391771452281814
    ry_1_3    cone_dt_1_2_2_11_4  0.008157887013753293
    ry_1_3    cone_dt_1_2_2_11_5  -0.0625
    ry_1_3    los_dt_0_1_0_2_7_1  0.031249999999999983
    ry_1_3    los_dt_0_1_0_2_8_1  0.0541265877365274
    ry_1_3    los_0_1_0_3_7_1  0.4999999999999997
    ry_1_3    los_0_1_0_3_8_1  0.8660254037844384
    ry_1_3    los_dt_1_2_0_2_1_0  -0.031249999999999997
    ry_1_3    los_dt_1_2_0_2_2_0  -0.05412658773652741
    ry_1_3    los_dt_1_2_0_2_4_0  -0.05412658773652742
    ry_1_3    los_dt_1_2_0_2_5_0  -0.031249999999999997
    ry_1_3    los_dt_1_2_0_2_7_0  0.031249999999999983
    ry_1_3    los_dt_1_2_0_2_8_0  0.0541265877365274
    ry_1_3    los_dt_1_2_0_2_9_0  0.0625
    ry_1_3    los_dt_1_2_0_2_10_0  0.05412658773652741
    ry_1_3    los_dt_1_2_0_2_11_0  0.03125000000000003
    ry_1_3    los_1_2_0_3_1_0  -0.49999999999999994
    ry_1_3    los_1_2_0_3_2_0  -0.8660254037844386
    ry_1_3    los_1_2_0_3_4_0  -0.8660254037844387
    ry_1_3    los_1_2_0_3_5_0  -0.49999999999999994
    ry_1_3    los_1_2_0_3_7_0  0.4999999999999997
    ry_1_3    los_1_2_0_3_8_0  0.8660254037844384
    ry_1_3    los_1_2_0_3_9_0  1
    ry_1_3    los_1_2_0_3_10_0  0.8660254037844386
    ry_1_3    los_1_2_0_3_11_0  0.5000000000000004
    ry_1_3    los_dt_0_1_1_2_1_1  -0.031249999999999997
    ry_1_3    los_dt_0_1_1_2_2_1  -0.05412658773652741
    ry_1_3    los_dt_0_1_1_2_3_1  -0.0625
    ry_1_3    los_dt_0_1_1_2_4_1  -0.05412658773652742
    ry_1_3    los_dt_0_1_1_2_11_1  0.03125000000000003
    ry_1_3    los_0_1_1_3_1_1  -0.49999999999999994
    ry_1_3    los_0_1_1_3_2_1  -0.8660254037844386
    ry_1_3    los_0_1_1_3_3_1  -1
    ry_1_3    los_0_1_1_3_4_1  -0.8660254037844387
    ry_1_3    los_0_1_1_3_11_1  0.5000000000000004
    ry_1_3    los_dt_1_2_1_2_1_0  -0.031249999999999997
    ry_1_3    los_dt_1_2_1_2_2_0  -0.05412658773652741
    ry_1_3    los_dt_1_2_1_2_3_0  -0.0625
    ry_1_3    los_dt_1_2_1_2_4_0  -0.05412658773652742
    ry_1_3    los_dt_1_2_1_2_5_0  -0.031249999999999997
    ry_1_3    los_dt_1_2_1_2_7_0  0.031249999999999983
    ry_1_3    los_dt_1_2_1_2_8_0  0.0541265877365274
    ry_1_3    los_dt_1_2_1_2_9_0  0.0625
    ry_1_3    los_dt_1_2_1_2_10_0  0.05412658773652741
    ry_1_3    los_dt_1_2_1_2_11_0  0.03125000000000003
    ry_1_3    los_1_2_1_3_1_0  -0.49999999999999994
    ry_1_3    los_1_2_1_3_2_0  -0.8660254037844386
    ry_1_3    los_1_2_1_3_3_0  -1
    ry_1_3    los_1_2_1_3_4_0  -0.8660254037844387
    ry_1_3    los_1_2_1_3_5_0  -0.49999999999999994
    ry_1_3    los_1_2_1_3_7_0  0.4999999999999997
    ry_1_3    los_1_2_1_3_8_0  0.8660254037844384
    ry_1_3    los_1_2_1_3_9_0  1
    ry_1_3    los_1_2_1_3_10_0  0.8660254037844386
    ry_1_3    los_1_2_1_3_11_0  0.5000000000000004
    ry_1_3    los_dt_0_1_2_2_1_1  -0.031249999999999997
    ry_1_3    los_dt_0_1_2_2_2_1  -0.05412658773652741
    ry_1_3    los_dt_0_1_2_2_9_1  0.0625
    ry_1_3    los_dt_0_1_2_2_10_1  0.05412658773652741
    ry_1_3    los_dt_0_1_2_2_11_1  0.03125000000000003
    ry_1_3    los_dt_0_1_2_2_13_1  0.01293491194027446
    ry_1_3    los_0_1_2_3_1_1  -0.49999999999999994
    ry_1_3    los_0_1_2_3_2_1  -0.8660254037844386
    ry_1_3    los_0_1_2_3_9_1  1
    ry_1_3    los_0_1_2_3_10_1  0.8660254037844386
    ry_1_3    los_0_1_2_3_11_1  0.5000000000000004
    ry_1_3    los_0_1_2_3_13_1  0.20695859104439135
    ry_1_3    los_dt_1_2_2_2_1_0  -0.031249999999999997
    ry_1_3    los_dt_1_2_2_2_2_0  -0.05412658773652741
    ry_1_3    los_dt_1_2_2_2_5_0  -0.031249999999999997
    ry_1_3    los_dt_1_2_2_2_7_0  0.031249999999999983
    ry_1_3    los_dt_1_2_2_2_8_0  0.0541265877365274
    ry_1_3    los_dt_1_2_2_2_9_0  0.0625
    ry_1_3    los_dt_1_2_2_2_10_0  0.05412658773652741
    ry_1_3    los_dt_1_2_2_2_11_0  0.03125000000000003
    ry_1_3    los_dt_1_2_2_2_12_0  0.06174497039926414
    ry_1_3    los_dt_1_2_2_2_13_0  0.01293491194027446
    ry_1_3    los_dt_1_2_2_2_14_0  -0.06048890667426699
    ry_1_3    los_dt_1_2_2_2_15_0  -0.012875655065615112
    ry_1_3    los_1_2_2_3_1_0  -0.49999999999999994
    ry_1_3    los_1_2_2_3_2_0  -0.8660254037844386
    ry_1_3    los_1_2_2_3_5_0  -0.49999999999999994
    ry_1_3    los_1_2_2_3_7_0  0.4999999999999997
    ry_1_3    los_1_2_2_3_8_0  0.8660254037844384
    ry_1_3    los_1_2_2_3_9_0  1
    ry_1_3    los_1_2_2_3_10_0  0.8660254037844386
    ry_1_3    los_1_2_2_3_11_0  0.5000000000000004
    ry_1_3    los_1_2_2_3_12_0  0.9879195263882262
    ry_1_3    los_1_2_2_3_13_0  0.20695859104439135
    ry_1_3    los_1_2_2_3_14_0  -0.9678225067882719
    ry_1_3    los_1_2_2_3_15_0  -0.2060104810498418
    ry_1_3    front_0_1_3_0_0  -0.8660254037844387
    ry_1_3    front_0_1_3_1_0  -1
    ry_1_3    front_0_1_3_2_0  -0.8660254037844387
    ry_1_3    front_0_1_3_3_0  -0.49999999999999994
    ry_1_3    front_0_1_3_5_0  0.5000000000000002
    ry_1_3    front_0_1_3_6_0  0.8660254037844387
    ry_1_3    front_0_1_3_7_0  1
    ry_1_3    front_0_1_3_8_0  0.8660254037844387
    ry_1_3    front_0_1_3_9_0  0.5000000000000004
    ry_1_3    front_0_1_3_11_0  -0.4999999999999994
    ry_1_3    front_0_1_3_0_1  -0.3826834323650898
    ry_1_3    front_0_1_3_1_1  0.13052619222005132
    ry_1_3    front_0_1_3_2_1  0.6087614290087208
    ry_1_3    front_0_1_3_3_1  0.9238795325112868
    ry_1_3    front_0_1_3_4_1  0.9914448613738104
    ry_1_3    front_0_1_3_5_1  0.7933533402912349
    ry_1_3    front_0_1_3_6_1  0.3826834323650895
    ry_1_3    front_0_1_3_7_1  -0.13052619222005124
    ry_1_3    front_0_1_3_8_1  -0.6087614290087202
    ry_1_3    front_0_1_3_9_1  -0.9238795325112866
    ry_1_3    front_0_1_3_10_1  -0.9914448613738104
    ry_1_3    front_0_1_3_11_1  -0.7933533402912357
    ry_1_3    front_0_1_3_0_2  -0.13052619222005132
    ry_1_3    front_0_1_3_1_2  0.3826834323650898
    ry_1_3    front_0_1_3_2_2  0.7933533402912352
    ry_1_3    front_0_1_3_3_2  0.9914448613738104
    ry_1_3    front_0_1_3_4_2  0.9238795325112867
    ry_1_3    front_0_1_3_5_2  0.6087614290087207
    ry_1_3    front_0_1_3_6_2  0.13052619222005152
    ry_1_3    front_0_1_3_7_2  -0.38268343236509
    ry_1_3    front_0_1_3_8_2  -0.7933533402912349
    ry_1_3    front_0_1_3_9_2  -0.9914448613738103
    ry_1_3    front_0_1_3_10_2  -0.9238795325112868
    ry_1_3    front_0_1_3_11_2  -0.6087614290087212
    ry_1_3    front_0_1_3_0_3  0.13052619222005132
    ry_1_3    front_0_1_3_1_3  0.6087614290087208
    ry_1_3    front_0_1_3_2_3  0.9238795325112867
    ry_1_3    front_0_1_3_3_3  0.9914448613738104
    ry_1_3    front_0_1_3_4_3  0.7933533402912353
    ry_1_3    front_0_1_3_5_3  0.3826834323650895
    ry_1_3    front_0_1_3_6_3  -0.13052619222005124
    ry_1_3    front_0_1_3_7_3  -0.6087614290087202
    ry_1_3    front_0_1_3_8_3  -0.9238795325112867
    ry_1_3    front_0_1_3_9_3  -0.9914448613738104
    ry_1_3    front_0_1_3_10_3  -0.7933533402912353
    ry_1_3    front_0_1_3_11_3  -0.3826834323650902
    ry_1_3    front_0_1_3_0_4  0.38268343236508984
    ry_1_3    front_0_1_3_1_4  0.7933533402912352
    ry_1_3    front_0_1_3_2_4  0.9914448613738104
    ry_1_3    front_0_1_3_3_4  0.9238795325112864
    ry_1_3    front_0_1_3_4_4  0.6087614290087207
    ry_1_3    front_0_1_3_5_4  0.13052619222005152
    ry_1_3    front_0_1_3_6_4  -0.38268343236509017
    ry_1_3    front_0_1_3_7_4  -0.7933533402912349
    ry_1_3    front_0_1_3_8_4  -0.9914448613738106
    ry_1_3    front_0_1_3_9_4  -0.9238795325112871
    ry_1_3    front_0_1_3_10_4  -0.6087614290087211
    ry_1_3    front_0_1_3_11_4  -0.13052619222005268
    ry_1_3    front_0_1_3_0_5  0.8660254037844387
    ry_1_3    front_0_1_3_1_5  0.5000000000000001
    ry_1_3    front_0_1_3_3_5  -0.5000000000000002
    ry_1_3    front_0_1_3_4_5  -0.8660254037844384
    ry_1_3    front_0_1_3_5_5  -1
    ry_1_3    front_0_1_3_6_5  -0.8660254037844386
    ry_1_3    front_0_1_3_7_5  -0.5000000000000004
    ry_1_3    front_0_1_3_9_5  0.4999999999999994
    ry_1_3    front_0_1_3_10_5  0.8660254037844384
    ry_1_3    front_0_1_3_11_5  1
    ry_1_3    seg_1_0_2_0_1  1
    ry_1_3    seg_1_1_2_0_1  1
    ry_1_3    seg_1_1_2_2_1  -1
    ry_1_3    seg_1_2_2_0_1  0.9879195263882262
    ry_1_3    seg_1_2_2_1_1  1
    ry_1_3    seg_1_2_2_2_1  0.20695859104439118
    ry_1_3    seg_1_2_2_4_1  -0.9678225067882719
    ry_1_3    sweep_0_1_2_yp_2  1
    ry_1_3    sweep_0_1_2_yn_2  -1
    ry_1_3    sweep_1_2_2_yp_2  -1
    ry_1_3    sweep_1_2_2_yn_2  1
    xi_1_3    speed_update_1_2  1
    xi_1_3    rest_1    1
    MARKER0002  'MARKER'  'INTORG'
    bori_1_0_0  ori_onehot_1_0  1
    bori_1_0_1  ori_onehot_1_0  1
    bori_1_0_1  psi_def_1_0  -0.5235987755982988
    bori_1_0_2  ori_onehot_1_0  1
    bori_1_0_2  psi_def_1_0  -1.0471975511965976
    bori_1_0_3  ori_onehot_1_0  1
    bori_1_0_3  psi_def_1_0  -1.5707963267948966
    bori_1_0_4  ori_onehot_1_0  1
    bori_1_0_4  psi_def_1_0  -2.0943951023931953
    bori_1_0_5  ori_onehot_1_0  1
    bori_1_0_5  psi_def_1_0  -2.6179938779914944
    bori_1_0_6  ori_onehot_1_0  1
    bori_1_0_6  psi_def_1_0  -3.141592653589793
    bori_1_0_7  ori_onehot_1_0  1
    bori_1_0_7  psi_def_1_0  -3.665191429188092
    bori_1_0_8  ori_onehot_1_0  1
    bori_1_0_8  psi_def_1_0  -4.1887902047863905
    bori_1_0_9  ori_onehot_1_0  1
    bori_1_0_9  psi_def_1_0  -4.71238898038469
    bori_1_0_10  ori_onehot_1_0  1
    bori_1_0_10  psi_def_1_0  -5.235987755982989
    bori_1_0_11  ori_onehot_1_0  1
    bori_1_0_11  psi_def_1_0  -5.759586531581287
    bori_1_1_0  ori_onehot_1_1  1
    bori_1_1_0  dyn_x_up_1_1_0  0.88
    bori_1_1_0  dyn_x_lo_1_1_0  1.76
    bori_1_1_0  dyn_y_up_1_1_0  0.88
    bori_1_1_0  dyn_y_lo_1_1_0  0.88
    bori_1_1_0  lead_x_up_1_1_0  0.44
    bori_1_1_0  lead_x_lo_1_1_0  0.88
    bori_1_1_0  lead_y_up_1_1_0  0.44
    bori_1_1_0  lead_y_lo_1_1_0  0.44
    bori_1_1_0  cone_1_2_1_0_0  5.164372326766395
    bori_1_1_0  cone_1_2_1_0_1  2.730155898731542
    bori_1_1_0  cone_1_2_1_0_2  2.2309329363343866
    bori_1_1_0  cone_1_2_1_0_3  2.2309329363343844
    bori_1_1_0  cone_1_2_1_0_4  2.730155898731543
    bori_1_1_0  cone_1_2_1_0_5  5.1643723267663955
    bori_1_1_0  cone_dt_1_2_1_0_0  5.39516071001526
    bori_1_1_0  cone_dt_1_2_1_0_1  2.941321677140748
    bori_1_1_0  cone_dt_1_2_1_0_2  2.38118338402036
    bori_1_1_0  cone_dt_1_2_1_0_3  2.38118338402036
    bori_1_1_0  cone_dt_1_2_1_0_4  2.9413216771407473
    bori_1_1_0  cone_dt_1_2_1_0_5  5.39516071001526
    bori_1_1_0  front_0_1_1_0_0  3.2865257242972152
    bori_1_1_0  front_0_1_1_0_1  5.644521645118548
    bori_1_1_0  front_0_1_1_0_2  5.1956816893435995
    bori_1_1_0  front_0_1_1_0_3  4.994671353324723
    bori_1_1_0  front_0_1_1_0_4  5.055189159276309
    bori_1_1_0  front_0_1_1_0_5  1.9528466024691795
    bori_1_1_1  ori_onehot_1_1  1
    bori_1_1_1  dyn_x_up_1_1_1  0.88
    bori_1_1_1  dyn_x_lo_1_1_1  1.642102355330306
    bori_1_1_1  dyn_y_up_1_1_1  0.88
    bori_1_1_1  dyn_y_lo_1_1_1  1.3199999999999998
    bori_1_1_1  lead_x_up_1_1_1  0.44
    bori_1_1_1  lead_x_lo_1_1_1  0.821051177665153
    bori_1_1_1  lead_y_up_1_1_1  0.44
    bori_1_1_1  lead_y_lo_1_1_1  0.6599999999999999
    bori_1_1_1  psi_def_1_1  -0.5235987755982988
    bori_1_1_1  cone_1_2_1_1_0  3.382
    bori_1_1_1  cone_1_2_1_1_1  2.230932936334388
    bori_1_1_1  cone_1_2_1_1_2  2.7301558987315424
    bori_1_1_1  cone_1_2_1_1_3  2.8691329640438363
    bori_1_1_1  cone_1_2_1_1_4  2.6383930749406908
    bori_1_1_1  cone_1_2_1_1_5  5.621904081496943
    bori_1_1_1  cone_dt_1_2_1_1_0  3.492
    bori_1_1_1  cone_dt_1_2_1_1_1  2.38118338402036
    bori_1_1_1  cone_dt_1_2_1_1_2  2.941321677140748
    bori_1_1_1  cone_dt_1_2_1_1_3  3.111830837912822
    bori_1_1_1  cone_dt_1_2_1_1_4  2.8810909488096783
    bori_1_1_1  cone_dt_1_2_1_1_5  5.852692464745808
    bori_1_1_1  front_0_1_1_1_0  2.351
    bori_1_1_1  front_0_1_1_1_1  4.979806980974965
    bori_1_1_1  front_0_1_1_1_2  5.0700535316260655
    bori_1_1_1  front_0_1_1_1_3  5.003967233571531
    bori_1_1_1  front_0_1_1_1_4  4.78605175881101
    bori_1_1_1  front_0_1_1_1_5  2.5714295348648806
    bori_1_1_2  ori_onehot_1_1  1
    bori_1_1_2  dyn_x_up_1_1_2  0.88
    bori_1_1_2  dyn_x_lo_1_1_2  1.32
    bori_1_1_2  dyn_y_up_1_1_2  0.88
    bori_1_1_2  dyn_y_lo_1_1_2  1.642102355330306
    bori_1_1_2  lead_x_up_1_1_2  0.44
    bori_1_1_2  lead_x_lo_1_1_2  0.66
    bori_1_1_2  lead_y_up_1_1_2  0.44
    bori_1_1_2  lead_y_lo_1_1_2  0.821051177665153
    bori_1_1_2  psi_def_1_1  -1.0471975511965976
    bori_1_1_2  cone_1_2_1_2_0  5.164372326766395
    bori_1_1_2  cone_1_2_1_2_1  2.8691329640438363
    bori_1_1_2  cone_1_2_1_2_2  2.6383930749406925
    bori_1_1_2  cone_1_2_1_2_3  2.053660773548796
    bori_1_1_2  cone_1_2_1_2_4  1.1547845998921837
    bori_1_1_2  cone_1_2_1_2_5  4.632000000000001
    bori_1_1_2  cone_dt_1_2_1_2_0  5.39516071001526
    bori_1_1_2  cone_dt_1_2_1_2_1  3.111830837912822
    bori_1_1_2  cone_dt_1_2_1_2_2  2.8810909488096783
    bori_1_1_2  cone_dt_1_2_1_2_3  2.2648265519580004
    bori_1_1_2  cone_dt_1_2_1_2_4  1.3050350475781642
    bori_1_1_2  cone_dt_1_2_1_2_5  4.742000000000001
    bori_1_1_2  front_0_1_1_2_0  2.9915257242972157
    bori_1_1_2  front_0_1_1_2_1  4.989102861221776
    bori_1_1_2  front_0_1_1_2_2  4.800916131160765
    bori_1_1_2  front_0_1_1_2_3  4.474737821465248
    bori_1_1_2  front_0_1_1_2_4  4.032796444905832
    bori_1_1_2  front_0_1_1_2_5  2.501
    bori_1_1_3  ori_onehot_1_1  1
    bori_1_1_3  dyn_x_up_1_1_3  0.88
    bori_1_1_3  dyn_x_lo_1_1_3  0.88
    bori_1_1_3  dyn_y_up_1_1_3  0.88
    bori_1_1_3  dyn_y_lo_1_1_3  1.76
    bori_1_1_3  lead_x_up_1_1_3  0.44
    bori_1_1_3  lead_x_lo_1_1_3  0.44
    bori_1_1_3  lead_y_up_1_1_3  0.44
    bori_1_1_3  lead_y_lo_1_1_3  0.88
    bori_1_1_3  psi_def_1_1  -1.5707963267948966
    bori_1_1_3  cone_1_2_1_3_0  5.621904081496943
    bori_1_1_3  cone_1_2_1_3_1  2.053660773548796
    bori_1_1_3  cone_1_2_1_3_2  1.1547845998921837
    bori_1_1_3  cone_1_2_1_3_3  1.1547845998921855
    bori_1_1_3  cone_1_2_1_3_4  2.053660773548796
    bori_1_1_3  cone_1_2_1_3_5  5.621904081496944
    bori_1_1_3  cone_dt_1_2_1_3_0  5.852692464745807
    bori_1_1_3  cone_dt_1_2_1_3_1  2.2648265519580013
    bori_1_1_3  cone_dt_1_2_1_3_2  1.3050350475781616
    bori_1_1_3  cone_dt_1_2_1_3_3  1.3050350475781607
    bori_1_1_3  cone_dt_1_2_1_3_4  2.2648265519580035
    bori_1_1_3  cone_dt_1_2_1_3_5  5.852692464745808
    bori_1_1_3  front_0_1_1_3_0  2.830474546632063
    bori_1_1_3  front_0_1_1_3_1  4.459873449115493
    bori_1_1_3  front_0_1_1_3_2  4.047660817255585
    bori_1_1_3  front_0_1_1_3_3  4.124671270665415
    bori_1_1_3  front_0_1_1_3_4  4.685656674210897
    bori_1_1_3  front_0_1_1_3_5  3.3414295348648806
    bori_1_1_4  ori_onehot_1_1  1
    bori_1_1_4  dyn_x_up_1_1_4  1.3199999999999998
    bori_1_1_4  dyn_x_lo_1_1_4  0.88
    bori_1_1_4  dyn_y_up_1_1_4  0.88
    bori_1_1_4  dyn_y_lo_1_1_4  1.642102355330306
    bori_1_1_4  lead_x_up_1_1_4  0.6599999999999999
    bori_1_1_4  lead_x_lo_1_1_4  0.44
    bori_1_1_4  lead_y_up_1_1_4  0.44
    bori_1_1_4  lead_y_lo_1_1_4  0.821051177665153
    bori_1_1_4  psi_def_1_1  -2.0943951023931953
    bori_1_1_4  cone_1_2_1_4_0  4.632000000000001
    bori_1_1_4  cone_1_2_1_4_1  1.1547845998921895
    bori_1_1_4  cone_1_2_1_4_2  2.0536607735487964
    bori_1_1_4  cone_1_2_1_4_3  2.6383930749406934
    bori_1_1_4  cone_1_2_1_4_4  2.8691329640438363
    bori_1_1_4  cone_1_2_1_4_5  5.1643723267663955
    bori_1_1_4  cone_dt_1_2_1_4_0  4.742000000000001
    bori_1_1_4  cone_dt_1_2_1_4_1  1.3050350475781616
    bori_1_1_4  cone_dt_1_2_1_4_2  2.264826551958001
    bori_1_1_4  cone_dt_1_2_1_4_3  2.881090948809677
    bori_1_1_4  cone_dt_1_2_1_4_4  3.111830837912821
    bori_1_1_4  cone_dt_1_2_1_4_5  5.3951607100152605
    bori_1_1_4  front_0_1_1_4_0  1.9110000000000005
    bori_1_1_4  front_0_1_1_4_1  4.10980689831566
    bori_1_1_4  front_0_1_1_4_2  4.700521046560651
    bori_1_1_4  front_0_1_1_4_3  5.1600853742759085
    bori_1_1_4  front_0_1_1_4_4  5.457181331993603
    bori_1_1_4  front_0_1_1_4_5  3.286525724297216
    bori_1_1_5  ori_onehot_1_1  1
    bori_1_1_5  dyn_x_up_1_1_5  1.642102355330306
    bori_1_1_5  dyn_x_lo_1_1_5  0.88
    bori_1_1_5  dyn_y_up_1_1_5  0.88
    bori_1_1_5  dyn_y_lo_1_1_5  1.3199999999999998
    bori_1_1_5  lead_x_up_1_1_5  0.821051177665153
    bori_1_1_5  lead_x_lo_1_1_5  0.44
    bori_1_1_5  lead_y_up_1_1_5  0.44
    bori_1_1_5  lead_y_lo_1_1_5  0.6599999999999999
    bori_1_1_5  psi_def_1_1  -2.6179938779914944
    bori_1_1_5  cone_1_2_1_5_0  5.621904081496943
    bori_1_1_5  cone_1_2_1_5_1  2.6383930749406943
    bori_1_1_5  cone_1_2_1_5_2  2.8691329640438346
    bori_1_1_5  cone_1_2_1_5_3  2.7301558987315433
    bori_1_1_5  cone_1_2_1_5_4  2.2309329363343795
    bori_1_1_5  cone_1_2_1_5_5  3.382
    bori_1_1_5  cone_dt_1_2_1_5_0  5.852692464745808
    bori_1_1_5  cone_dt_1_2_1_5_1  2.8810909488096788
    bori_1_1_5  cone_dt_1_2_1_5_2  3.1118308379128203
    bori_1_1_5  cone_dt_1_2_1_5_3  2.9413216771407473
    bori_1_1_5  cone_dt_1_2_1_5_4  2.381183384020361
    bori_1_1_5  cone_dt_1_2_1_5_5  3.492
    bori_1_1_5  front_0_1_1_5_0  2.060474546632062
    bori_1_1_5  front_0_1_1_5_1  5.145221001926155
    bori_1_1_5  front_0_1_1_5_2  5.472045704343358
    bori_1_1_5  front_0_1_1_5_3  5.615142455807723
    bori_1_1_5  front_0_1_1_5_4  5.564759449185515
    bori_1_1_5  front_0_1_1_5_5  2.351
    bori_1_1_6  ori_onehot_1_1  1
    bori_1_1_6  dyn_x_up_1_1_6  1.76
    bori_1_1_6  dyn_x_lo_1_1_6  0.88
    bori_1_1_6  dyn_y_up_1_1_6  0.88
    bori_1_1_6  dyn_y_lo_1_1_6  0.88
    bori_1_1_6  lead_x_up_1_1_6  0.88
    bori_1_1_6  lead_x_lo_1_1_6  0.44
    bori_1_1_6  lead_y_up_1_1_6  0.44
    bori_1_1_6  lead_y_lo_1_1_6  0.44
    bori_1_1_6  psi_def_1_1  -3.141592653589793
    bori_1_1_6  cone_1_2_1_6_0  5.1643723267663955
    bori_1_1_6  cone_1_2_1_6_1  2.7301558987315437
    bori_1_1_6  cone_1_2_1_6_2  2.2309329363343813
    bori_1_1_6  cone_1_2_1_6_3  2.2309329363343857
    bori_1_1_6  cone_1_2_1_6_4  2.7301558987315446
    bori_1_1_6  cone_1_2_1_6_5  5.1643723267663955
    bori_1_1_6  cone_dt_1_2_1_6_0  5.39516071001526
    bori_1_1_6  cone_dt_1_2_1_6_1  2.9413216771407473
    bori_1_1_6  cone_dt_1_2_1_6_2  2.381183384020361
    bori_1_1_6  cone_dt_1_2_1_6_3  2.381183384020361
    bori_1_1_6  cone_dt_1_2_1_6_4  2.941321677140748
    bori_1_1_6  cone_dt_1_2_1_6_5  5.39516071001526
    bori_1_1_6  front_0_1_1_6_0  1.6578466024691798
    bori_1_1_6  front_0_1_1_6_1  5.600278083457969
    bori_1_1_6  front_0_1_1_6_2  5.57962382153527
    bori_1_1_6  front_0_1_1_6_3  5.780634157554148
    bori_1_1_6  front_0_1_1_6_4  6.189610569300207
    bori_1_1_6  front_0_1_1_6_5  2.9915257242972157
    bori_1_1_7  ori_onehot_1_1  1
    bori_1_1_7  dyn_x_up_1_1_7  1.642102355330306
    bori_1_1_7  dyn_x_lo_1_1_7  0.88
    bori_1_1_7  dyn_y_up_1_1_7  1.3199999999999998
    bori_1_1_7  dyn_y_lo_1_1_7  0.88
    bori_1_1_7  lead_x_up_1_1_7  0.821051177665153
    bori_1_1_7  lead_x_lo_1_1_7  0.44
    bori_1_1_7  lead_y_up_1_1_7  0.6599999999999999
    bori_1_1_7  lead_y_lo_1_1_7  0.44
    bori_1_1_7  psi_def_1_1  -3.665191429188092
    bori_1_1_7  cone_1_2_1_7_0  3.382
    bori_1_1_7  cone_1_2_1_7_1  2.2309329363343884
    bori_1_1_7  cone_1_2_1_7_2  2.730155898731542
    bori_1_1_7  cone_1_2_1_7_3  2.8691329640438363
    bori_1_1_7  cone_1_2_1_7_4  2.63839307494069
    bori_1_1_7  cone_1_2_1_7_5  5.621904081496943
    bori_1_1_7  cone_dt_1_2_1_7_0  3.4920000000000004
    bori_1_1_7  cone_dt_1_2_1_7_1  2.381183384020361
    bori_1_1_7  cone_dt_1_2_1_7_2  2.941321677140748
    bori_1_1_7  cone_dt_1_2_1_7_3  3.1118308379128212
    bori_1_1_7  cone_dt_1_2_1_7_4  2.8810909488096774
    bori_1_1_7  cone_dt_1_2_1_7_5  5.852692464745809
    bori_1_1_7  front_0_1_1_7_0  0.8109999999999999
    bori_1_1_7  front_0_1_1_7_1  5.765769785204393
    bori_1_1_7  front_0_1_1_7_2  6.204474941649962
    bori_1_1_7  front_0_1_1_7_3  6.409538305016788
    bori_1_1_7  front_0_1_1_7_4  6.366985145974656
    bori_1_1_7  front_0_1_1_7_5  2.830474546632063
    bori_1_1_8  ori_onehot_1_1  1
    bori_1_1_8  dyn_x_up_1_1_8  1.3200000000000003
    bori_1_1_8  dyn_x_lo_1_1_8  0.88
    bori_1_1_8  dyn_y_up_1_1_8  1.6421023553303058
    bori_1_1_8  dyn_y_lo_1_1_8  0.88
    bori_1_1_8  lead_x_up_1_1_8  0.6600000000000001
    bori_1_1_8  lead_x_lo_1_1_8  0.44
    bori_1_1_8  lead_y_up_1_1_8  0.8210511776651529
    bori_1_1_8  lead_y_lo_1_1_8  0.44
    bori_1_1_8  psi_def_1_1  -4.1887902047863905
    bori_1_1_8  cone_1_2_1_8_0  5.1643723267663955
    bori_1_1_8  cone_1_2_1_8_1  2.8691329640438363
    bori_1_1_8  cone_1_2_1_8_2  2.63839307494069
    bori_1_1_8  cone_1_2_1_8_3  2.0536607735488004
    bori_1_1_8  cone_1_2_1_8_4  1.1547845998921815
    bori_1_1_8  cone_1_2_1_8_5  4.632000000000001
    bori_1_1_8  cone_dt_1_2_1_8_0  5.395160710015258
    bori_1_1_8  cone_dt_1_2_1_8_1  3.1118308379128212
    bori_1_1_8  cone_dt_1_2_1_8_2  2.8810909488096774
    bori_1_1_8  cone_dt_1_2_1_8_3  2.2648265519580004
    bori_1_1_8  cone_dt_1_2_1_8_4  1.3050350475781616
    bori_1_1_8  cone_dt_1_2_1_8_5  4.742000000000001
    bori_1_1_8  front_0_1_1_8_0  1.952846602469179
    bori_1_1_8  front_0_1_1_8_1  6.394673932667033
    bori_1_1_8  front_0_1_1_8_2  6.381849518324412
    bori_1_1_8  front_0_1_1_8_3  6.1232955266280324
    bori_1_1_8  front_0_1_1_8_4  5.63663198483133
    bori_1_1_8  front_0_1_1_8_5  1.9110000000000005
    bori_1_1_9  ori_onehot_1_1  1
    bori_1_1_9  dyn_x_up_1_1_9  0.88
    bori_1_1_9  dyn_x_lo_1_1_9  0.88
    bori_1_1_9  dyn_y_up_1_1_9  1.76
    bori_1_1_9  dyn_y_lo_1_1_9  0.88
    bori_1_1_9  lead_x_up_1_1_9  0.44
    bori_1_1_9  lead_x_lo_1_1_9  0.44
    bori_1_1_9  lead_y_up_1_1_9  0.88
    bori_1_1_9  lead_y_lo_1_1_9  0.44
    bori_1_1_9  psi_def_1_1  -4.71238898038469
    bori_1_1_9  cone_1_2_1_9_0  5.621904081496943
    bori_1_1_9  cone_1_2_1_9_1  2.053660773548801
    bori_1_1_9  cone_1_2_1_9_2  1.1547845998921868
    bori_1_1_9  cone_1_2_1_9_3  1.1547845998921904
    bori_1_1_9  cone_1_2_1_9_4  2.05366077354879
    bori_1_1_9  cone_1_2_1_9_5  5.621904081496942
    bori_1_1_9  cone_dt_1_2_1_9_0  5.852692464745808
    bori_1_1_9  cone_dt_1_2_1_9_1  2.2648265519580018
    bori_1_1_9  cone_dt_1_2_1_9_2  1.3050350475781651
    bori_1_1_9  cone_dt_1_2_1_9_3  1.3050350475781616
    bori_1_1_9  cone_dt_1_2_1_9_4  2.2648265519579973
    bori_1_1_9  cone_dt_1_2_1_9_5  5.852692464745807
    bori_1_1_9  front_0_1_1_9_0  2.5714295348648806
    bori_1_1_9  front_0_1_1_9_1  6.108431154278277
    bori_1_1_9  front_0_1_1_9_2  5.6514963571810855
    bori_1_1_9  front_0_1_1_9_3  5.5744859037712535
    bori_1_1_9  front_0_1_1_9_4  5.882647929182872
    bori_1_1_9  front_0_1_1_9_5  2.060474546632063
    bori_1_1_10  ori_onehot_1_1  1
    bori_1_1_10  dyn_x_up_1_1_10  0.88
    bori_1_1_10  dyn_x_lo_1_1_10  1.32
    bori_1_1_10  dyn_y_up_1_1_10  1.642102355330306
    bori_1_1_10  dyn_y_lo_1_1_10  0.88
    bori_1_1_10  lead_x_up_1_1_10  0.44
    bori_1_1_10  lead_x_lo_1_1_10  0.66
    bori_1_1_10  lead_y_up_1_1_10  0.821051177665153
    bori_1_1_10  lead_y_lo_1_1_10  0.44
    bori_1_1_10  psi_def_1_1  -5.235987755982989
    bori_1_1_10  cone_1_2_1_10_0  4.632000000000001
    bori_1_1_10  cone_1_2_1_10_1  1.1547845998921829
    bori_1_1_10  cone_1_2_1_10_2  2.053660773548799
    bori_1_1_10  cone_1_2_1_10_3  2.6383930749406908
    bori_1_1_10  cone_1_2_1_10_4  2.8691329640438354
    bori_1_1_10  cone_1_2_1_10_5  5.164372326766397
    bori_1_1_10  cone_dt_1_2_1_10_0  4.742000000000001
    bori_1_1_10  cone_dt_1_2_1_10_1  1.3050350475781616
    bori_1_1_10  cone_dt_1_2_1_10_2  2.264826551957999
    bori_1_1_10  cone_dt_1_2_1_10_3  2.8810909488096774
    bori_1_1_10  cone_dt_1_2_1_10_4  3.1118308379128203
    bori_1_1_10  cone_dt_1_2_1_10_5  5.3951607100152605
    bori_1_1_10  front_0_1_1_10_0  2.501
    bori_1_1_10  front_0_1_1_10_1  5.559621531421499
    bori_1_1_10  front_0_1_1_10_2  5.897512301532628
    bori_1_1_10  front_0_1_1_10_3  6.022680275209266
    bori_1_1_10  front_0_1_1_10_4  5.926595461895206
    bori_1_1_10  front_0_1_1_10_5  1.6578466024691807
    bori_1_1_11  ori_onehot_1_1  1
    bori_1_1_11  dyn_x_up_1_1_11  0.88
    bori_1_1_11  dyn_x_lo_1_1_11  1.6421023553303058
    bori_1_1_11  dyn_y_up_1_1_11  1.3200000000000003
    bori_1_1_11  dyn_y_lo_1_1_11  0.88
    bori_1_1_11  lead_x_up_1_1_11  0.44
    bori_1_1_11  lead_x_lo_1_1_11  0.8210511776651529
    bori_1_1_11  lead_y_up_1_1_11  0.6600000000000001
    bori_1_1_11  lead_y_lo_1_1_11  0.44
    bori_1_1_11  psi_def_1_1  -5.759586531581287
    bori_1_1_11  cone_1_2_1_11_0  5.621904081496942
    bori_1_1_11  cone_1_2_1_11_1  2.638393074940694
    bori_1_1_11  cone_1_2_1_11_2  2.8691329640438354
    bori_1_1_11  cone_1_2_1_11_3  2.7301558987315433
    bori_1_1_11  cone_1_2_1_11_4  2.230932936334384
    bori_1_1_11  cone_1_2_1_11_5  3.3819999999999997
    bori_1_1_11  cone_dt_1_2_1_11_0  5.852692464745807
    bori_1_1_11  cone_dt_1_2_1_11_1  2.8810909488096756
    bori_1_1_11  cone_dt_1_2_1_11_2  3.11183083791282
    bori_1_1_11  cone_dt_1_2_1_11_3  2.9413216771407478
    bori_1_1_11  cone_dt_1_2_1_11_4  2.381183384020363
    bori_1_1_11  cone_dt_1_2_1_11_5  3.4920000000000004
    bori_1_1_11  front_0_1_1_11_0  3.3414295348648806
    bori_1_1_11  front_0_1_1_11_1  6.0078159028595115
    bori_1_1_11  front_0_1_1_11_2  5.94145983424496
    bori_1_1_11  front_0_1_1_11_3  5.659386017468304
    bori_1_1_11  front_0_1_1_11_4  5.180817316993848
    bori_1_1_11  front_0_1_1_11_5  0.8109999999999999
    bori_1_2_0  ori_onehot_1_2  1
    bori_1_2_0  dyn_x_up_1_2_0  0.88
    bori_1_2_0  dyn_x_lo_1_2_0  1.76
    bori_1_2_0  dyn_y_up_1_2_0  0.88
    bori_1_2_0  dyn_y_lo_1_2_0  0.88
    bori_1_2_0  lead_x_up_1_2_0  0.44
    bori_1_2_0  lead_x_lo_1_2_0  0.88
    bori_1_2_0  lead_y_up_1_2_0  0.44
    bori_1_2_0  lead_y_lo_1_2_0  0.44
    bori_1_2_0  cone_1_2_2_0_0  5.164372326766395
    bori_1_2_0  cone_1_2_2_0_1  2.730155898731542
    bori_1_2_0  cone_1_2_2_0_2  2.2309329363343866
    bori_1_2_0  cone_1_2_2_0_3  2.2309329363343844
    bori_1_2_0  cone_1_2_2_0_4  2.730155898731543
    bori_1_2_0  cone_1_2_2_0_5  5.1643723267663955
    bori_1_2_0  cone_dt_1_2_2_0_0  5.39516071001526
    bori_1_2_0  cone_dt_1_2_2_0_1  2.941321677140748
    bori_1_2_0  cone_dt_1_2_2_0_2  2.38118338402036
    bori_1_2_0  cone_dt_1_2_2_0_3  2.38118338402036
    bori_1_2_0  cone_dt_1_2_2_0_4  2.9413216771407473
    bori_1_2_0  cone_dt_1_2_2_0_5  5.39516071001526
    bori_1_2_0  front_0_1_2_0_0  3.2865257242972152
    bori_1_2_0  front_0_1_2_0_1  5.644521645118548
    bori_1_2_0  front_0_1_2_0_2  5.1956816893435995
    bori_1_2_0  front_0_1_2_0_3  4.994671353324723
    bori_1_2_0  front_0_1_2_0_4  5.055189159276309
    bori_1_2_0  front_0_1_2_0_5  1.9528466024691795
    bori_1_2_1  ori_onehot_1_2  1
    bori_1_2_1  dyn_x_up_1_2_1  0.88
    bori_1_2_1  dyn_x_lo_1_2_1  1.642102355330306
    bori_1_2_1  dyn_y_up_1_2_1  0.88
    bori_1_2_1  dyn_y_lo_1_2_1  1.3199999999999998
    bori_1_2_1  lead_x_up_1_2_1  0.44
    bori_1_2_1  lead_x_lo_1_2_1  0.821051177665153
    bori_1_2_1  lead_y_up_1_2_1  0.44
    bori_1_2_1  lead_y_lo_1_2_1  0.6599999999999999
    bori_1_2_1  psi_def_1_2  -0.5235987755982988
    bori_1_2_1  cone_1_2_2_1_0  3.382
    bori_1_2_1  cone_1_2_2_1_1  2.230932936334388
    bori_1_2_1  cone_1_2_2_1_2  2.7301558987315424
    bori_1_2_1  cone_1_2_2_1_3  2.8691329640438363
    bori_1_2_1  cone_1_2_2_1_4  2.6383930749406908
    bori_1_2_1  cone_1_2_2_1_5  5.621904081496943
    bori_1_2_1  cone_dt_1_2_2_1_0  3.492
    bori_1_2_1  cone_dt_1_2_2_1_1  2.38118338402036
    bori_1_2_1  cone_dt_1_2_2_1_2  2.941321677140748
    bori_1_2_1  cone_dt_1_2_2_1_3  3.111830837912822
    bori_1_2_1  cone_dt_1_2_2_1_4  2.8810909488096783
    bori_1_2_1  cone_dt_1_2_2_1_5  5.852692464745808
    bori_1_2_1  front_0_1_2_1_0  2.351
    bori_1_2_1  front_0_1_2_1_1  4.979806980974965
    bori_1_2_1  front_0_1_2_1_2  5.0700535316260655
    bori_1_2_1  front_0_1_2_1_3  5.003967233571531
    bori_1_2_1  front_0_1_2_1_4  4.78605175881101
    bori_1_2_1  front_0_1_2_1_5  2.5714295348648806
    bori_1_2_2  ori_onehot_1_2  1
    bori_1_2_2  dyn_x_up_1_2_2  0.88
    bori_1_2_2  dyn_x_lo_1_2_2  1.32
    bori_1_2_2  dyn_y_up_1_2_2  0.88
    bori_1_2_2  dyn_y_lo_1_2_2  1.642102355330306
    bori_1_2_2  lead_x_up_1_2_2  0.44
    bori_1_2_2  lead_x_lo_1_2_2  0.66
    bori_1_2_2  lead_y_up_1_2_2  0.44
    bori_1_2_2  lead_y_lo_1_2_2  0.821051177665153
    bori_1_2_2  psi_def_1_2  -1.0471975511965976
    bori_1_2_2  cone_1_2_2_2_0  5.164372326766395
    bori_1_2_2  cone_1_2_2_2_1  2.8691329640438363
    bori_1_2_2  cone_1_2_2_2_2  2.6383930749406925
    bori_1_2_2  cone_1_2_2_2_3  2.053660773548796
    bori_1_2_2  cone_1_2_2_2_4  1.1547845998921837
    bori_1_2_2  cone_1_2_2_2_5  4.632000000000001
    bori_1_2_2  cone_dt_1_2_2_2_0  5.39516071001526
    bori_1_2_2  cone_dt_1_2_2_2_1  3.111830837912822
    bori_1_2_2  cone_dt_1_2_2_2_2  2.8810909488096783
    bori_1_2_2  cone_dt_1_2_2_2_3  2.2648265519580004
    bori_1_2_2  cone_dt_1_2_2_2_4  1.3050350475781642
    bori_1_2_2  cone_dt_1_2_2_2_5  4.742000000000001
    bori_1_2_2  front_0_1_2_2_0  2.9915257242972157
    bori_1_2_2  front_0_1_2_2_1  4.989102861221776
    bori_1_2_2  front_0_1_2_2_2  4.800916131160765
    bori_1_2_2  front_0_1_2_2_3  4.474737821465248
    bori_1_2_2  front_0_1_2_2_4  4.032796444905832
    bori_1_2_2  front_0_1_2_2_5  2.501
    bori_1_2_3  ori_onehot_1_2  1
    bori_1_2_3  dyn_x_up_1_2_3  0.88
    bori_1_2_3  dyn_x_lo_1_2_3  0.88
    bori_1_2_3  dyn_y_up_1_2_3  0.88
    bori_1_2_3  dyn_y_lo_1_2_3  1.76
    bori_1_2_3  lead_x_up_1_2_3  0.44
    bori_1_2_3  lead_x_lo_1_2_3  0.44
    bori_1_2_3  lead_y_up_1_2_3  0.44
    bori_1_2_3  lead_y_lo_1_2_3  0.88
    bori_1_2_3  psi_def_1_2  -1.5707963267948966
    bori_1_2_3  cone_1_2_2_3_0  5.621904081496943
    bori_1_2_3  cone_1_2_2_3_1  2.053660773548796
    bori_1_2_3  cone_1_2_2_3_2  1.1547845998921837
    bori_1_2_3  cone_1_2_2_3_3  1.1547845998921855
    bori_1_2_3  cone_1_2_2_3_4  2.053660773548796
    bori_1_2_3  cone_1_2_2_3_5  5.621904081496944
    bori_1_2_3  cone_dt_1_2_2_3_0  5.852692464745807
    bori_1_2_3  cone_dt_1_2_2_3_1  2.2648265519580013
    bori_1_2_3  cone_dt_1_2_2_3_2  1.3050350475781616
    bori_1_2_3  cone_dt_1_2_2_3_3  1.3050350475781607
    bori_1_2_3  cone_dt_1_2_2_3_4  2.2648265519580035
    bori_1_2_3  cone_dt_1_2_2_3_5  5.852692464745808
    bori_1_2_3  front_0_1_2_3_0  2.830474546632063
    bori_1_2_3  front_0_1_2_3_1  4.459873449115493
    bori_1_2_3  front_0_1_2_3_2  4.047660817255585
    bori_1_2_3  front_0_1_2_3_3  4.124671270665415
    bori_1_2_3  front_0_1_2_3_4  4.685656674210897
    bori_1_2_3  front_0_1_2_3_5  3.3414295348648806
    bori_1_2_4  ori_onehot_1_2  1
    bori_1_2_4  dyn_x_up_1_2_4  1.3199999999999998
    bori_1_2_4  dyn_x_lo_1_2_4  0.88
    bori_1_2_4  dyn_y_up_1_2_4  0.88
    bori_1_2_4  dyn_y_lo_1_2_4  1.642102355330306
    bori_1_2_4  lead_x_up_1_2_4  0.6599999999999999
    bori_1_2_4  lead_x_lo_1_2_4  0.44
    bori_1_2_4  lead_y_up_1_2_4  0.44
    bori_1_2_4  lead_y_lo_1_2_4  0.821051177665153
    bori_1_2_4  psi_def_1_2  -2.0943951023931953
    bori_1_2_4  cone_1_2_2_4_0  4.632000000000001
    bori_1_2_4  cone_1_2_2_4_1  1.1547845998921895
    bori_1_2_4  cone_1_2_2_4_2  2.0536607735487964
    bori_1_2_4  cone_1_2_2_4_3  2.6383930749406934
    bori_1_2_4  cone_1_2_2_4_4  2.8691329640438363
    bori_1_2_4  cone_1_2_2_4_5  5.1643723267663955
    bori_1_2_4  cone_dt_1_2_2_4_0  4.742000000000001
    bori_1_2_4  cone_dt_1_2_2_4_1  1.3050350475781616
    bori_1_2_4  cone_dt_1_2_2_4_2  2.264826551958001
    bori_1_2_4  cone_dt_1_2_2_4_3  2.881090948809677
    bori_1_2_4  cone_dt_1_2_2_4_4  3.111830837912821
    bori_1_2_4  cone_dt_1_2_2_4_5  5.3951607100152605
    bori_1_2_4  front_0_1_2_4_0  1.9110000000000005
    bori_1_2_4  front_0_1_2_4_1  4.10980689831566
    bori_1_2_4  front_0_1_2_4_2  4.700521046560651
    bori_1_2_4  front_0_1_2_4_3  5.1600853742759085
    bori_1_2_4  front_0_1_2_4_4  5.457181331993603
    bori_1_2_4  front_0_1_2_4_5  3.286525724297216
    bori_1_2_5  ori_onehot_1_2  1
    bori_1_2_5  dyn_x_up_1_2_5  1.642102355330306
    bori_1_2_5  dyn_x_lo_1_2_5  0.88
    bori_1_2_5  dyn_y_up_1_2_5  0.88
    bori_1_2_5  dyn_y_lo_1_2_5  1.3199999999999998
    bori_1_2_5  lead_x_up_1_2_5  0.821051177665153
    bori_1_2_5  lead_x_lo_1_2_5  0.44
    bori_1_2_5  lead_y_up_1_2_5  0.44
    bori_1_2_5  lead_y_lo_1_2_5  0.6599999999999999
    bori_1_2_5  psi_def_1_2  -2.6179938779914944
    bori_1_2_5  cone_1_2_2_5_0  5.621904081496943
    bori_1_2_5  cone_1_2_2_5_1  2.6383930749406943
    bori_1_2_5  cone_1_2_2_5_2  2.8691329640438346
    bori_1_2_5  cone_1_2_2_5_3  2.7301558987315433
    bori_1_2_5  cone_1_2_2_5_4  2.2309329363343795
    bori_1_2_5  cone_1_2_2_5_5  3.382
    bori_1_2_5  cone_dt_1_2_2_5_0  5.852692464745808
    bori_1_2_5  cone_dt_1_2_2_5_1  2.8810909488096788
    bori_1_2_5  cone_dt_1_2_2_5_2  3.1118308379128203
    bori_1_2_5  cone_dt_1_2_2_5_3  2.9413216771407473
    bori_1_2_5  cone_dt_1_2_2_5_4  2.381183384020361
    bori_1_2_5  cone_dt_1_2_2_5_5  3.492
    bori_1_2_5  front_0_1_2_5_0  2.060474546632062
    bori_1_2_5  front_0_1_2_5_1  5.145221001926155
    bori_1_2_5  front_0_1_2_5_2  5.472045704343358
    bori_1_2_5  front_0_1_2_5_3  5.615142455807723
    bori_1_2_5  front_0_1_2_5_4  5.564759449185515
    bori_1_2_5  front_0_1_2_5_5  2.351
    bori_1_2_6  ori_onehot_1_2  1
    bori_1_2_6  dyn_x_up_1_2_6  1.76
    bori_1_2_6  dyn_x_lo_1_2_6  0.88
    bori_1_2_6  dyn_y_up_1_2_6  0.88
    bori_1_2_6  dyn_y_lo_1_2_6  0.88
    bori_1_2_6  lead_x_up_1_2_6  0.88
    bori_1_2_6  lead_x_lo_1_2_6  0.44
    bori_1_2_6  lead_y_up_1_2_6  0.44
    bori_1_2_6  lead_y_lo_1_2_6  0.44
    bori_1_2_6  psi_def_1_2  -3.141592653589793
    bori_1_2_6  cone_1_2_2_6_0  5.1643723267663955
    bori_1_2_6  cone_1_2_2_6_1  2.7301558987315437
    bori_1_2_6  cone_1_2_2_6_2  2.2309329363343813
    bori_1_2_6  cone_1_2_2_6_3  2.2309329363343857
    bori_1_2_6  cone_1_2_2_6_4  2.7301558987315446
    bori_1_2_6  cone_1_2_2_6_5  5.1643723267663955
    bori_1_2_6  cone_dt_1_2_2_6_0  5.39516071001526
    bori_1_2_6  cone_dt_1_2_2_6_1  2.9413216771407473
    bori_1_2_6  cone_dt_1_2_2_6_2  2.381183384020361
    bori_1_2_6  cone_dt_1_2_2_6_3  2.381183384020361
    bori_1_2_6  cone_dt_1_2_2_6_4  2.941321677140748
    bori_1_2_6  cone_dt_1_2_2_6_5  5.39516071001526
    bori_1_2_6  front_0_1_2_6_0  1.6578466024691798
    bori_1_2_6  front_0_1_2_6_1  5.600278083457969
    bori_1_2_6  front_0_1_2_6_2  5.57962382153527
    bori_1_2_6  front_0_1_2_6_3  5.780634157554148
    bori_1_2_6  front_0_1_2_6_4  6.189610569300207
    bori_1_2_6  front_0_1_2_6_5  2.9915257242972157
    bori_1_2_7  ori_onehot_1_2  1
    bori_1_2_7  dyn_x_up_1_2_7  1.642102355330306
    bori_1_2_7  dyn_x_lo_1_2_7  0.88
    bori_1_2_7  dyn_y_up_1_2_7  1.3199999999999998
    bori_1_2_7  dyn_y_lo_1_2_7  0.88
    bori_1_2_7  lead_x_up_1_2_7  0.821051177665153
    bori_1_2_7  lead_x_lo_1_2_7  0.44
    bori_1_2_7  lead_y_up_1_2_7  0.6599999999999999
    bori_1_2_7  lead_y_lo_1_2_7  0.44
    bori_1_2_7  psi_def_1_2  -3.665191429188092
    bori_1_2_7  cone_1_2_2_7_0  3.382
    bori_1_2_7  cone_1_2_2_7_1  2.2309329363343884
    bori_1_2_7  cone_1_2_2_7_2  2.730155898731542
    bori_1_2_7  cone_1_2_2_7_3  2.8691329640438363
    bori_1_2_7  cone_1_2_2_7_4  2.63839307494069
    bori_1_2_7  cone_1_2_2_7_5  5.621904081496943
    bori_1_2_7  cone_dt_1_2_2_7_0  3.4920000000000004
    bori_1_2_7  cone_dt_1_2_2_7_1  2.381183384020361
    bori_1_2_7  cone_dt_1_2_2_7_2  2.941321677140748
    bori_1_2_7  cone_dt_1_2_2_7_3  3.1118308379128212
    bori_1_2_7  cone_dt_1_2_2_7_4  2.8810909488096774
    bori_1_2_7  cone_dt_1_2_2_7_5  5.852692464745809
    bori_1_2_7  front_0_1_2_7_0  0.8109999999999999
    bori_1_2_7  front_0_1_2_7_1  5.765769785204393
    bori_1_2_7  front_0_1_2_7_2  6.204474941649962
    bori_1_2_7  front_0_1_2_7_3  6.409538305016788
    bori_1_2_7  front_0_1_2_7_4  6.366985145974656
    bori_1_2_7  front_0_1_2_7_5  2.830474546632063
    bori_1_2_8  ori_onehot_1_2  1
    bori_1_2_8  dyn_x_up_1_2_8  1.3200000000000003
    bori_1_2_8  dyn_x_lo_1_2_8  0.88
    bori_1_2_8  dyn_y_up_1_2_8  1.6421023553303058
    bori_1_2_8  dyn_y_lo_1_2_8  0.88
    bori_1_2_8  lead_x_up_1_2_8  0.6600000000000001
    bori_1_2_8  lead_x_lo_1_2_8  0.44
    bori_1_2_8  lead_y_up_1_2_8  0.8210511776651529
    bori_1_2_8  lead_y_lo_1_2_8  0.44
    bori_1_2_8  psi_def_1_2  -4.1887902047863905
    bori_1_2_8  cone_1_2_2_8_0  5.1643723267663955
    bori_1_2_8  cone_1_2_2_8_1  2.8691329640438363
    bori_1_2_8  cone_1_2_2_8_2  2.63839307494069
    bori_1_2_8  cone_1_2_2_8_3  2.0536607735488004
    bori_1_2_8  cone_1_2_2_8_4  1.1547845998921815
    bori_1_2_8  cone_1_2_2_8_5  4.632000000000001
    bori_1_2_8  cone_dt_1_2_2_8_0  5.395160710015258
    bori_1_2_8  cone_dt_1_2_2_8_1  3.1118308379128212
    bori_1_2_8  cone_dt_1_2_2_8_2  2.8810909488096774
    bori_1_2_8  cone_dt_1_2_2_8_3  2.2648265519580004
    bori_1_2_8  cone_dt_1_2_2_8_4  1.3050350475781616
    bori_1_2_8  cone_dt_1_2_2_8_5  4.742000000000001
    bori_1_2_8  front_0_1_2_8_0  1.952846602469179
    bori_1_2_8  front_0_1_2_8_1  6.394673932667033
    bori_1_2_8  front_0_1_2_8_2  6.381849518324412
    bori_1_2_8  front_0_1_2_8_3  6.1232955266280324
    bori_1_2_8  front_0_1_2_8_4  5.63663198483133
    bori_1_2_8  front_0_1_2_8_5  1.9110000000000005
    bori_1_2_9  ori_onehot_1_2  1
    bori_1_2_9  dyn_x_up_1_2_9  0.88
    bori_1_2_9  dyn_x_lo_1_2_9  0.88
    bori_1_2_9  dyn_y_up_1_2_9  1.76
    bori_1_2_9  dyn_y_lo_1_2_9  0.88
    bori_1_2_9  lead_x_up_1_2_9  0.44
    bori_1_2_9  lead_x_lo_1_2_9  0.44
    bori_1_2_9  lead_y_up_1_2_9  0.88
    bori_1_2_9  lead_y_lo_1_2_9  0.44
    bori_1_2_9  psi_def_1_2  -4.71238898038469
    bori_1_2_9  cone_1_2_2_9_0  5.621904081496943
    bori_1_2_9  cone_1_2_2_9_1  2.053660773548801
    bori_1_2_9  cone_1_2_2_9_2  1.1547845998921868
    bori_1_2_9  cone_1_2_2_9_3  1.1547845998921904
    bori_1_2_9  cone_1_2_2_9_4  2.05366077354879
    bori_1_2_9  cone_1_2_2_9_5  5.621904081496942
    bori_1_2_9  cone_dt_1_2_2_9_0  5.852692464745808
    bori_1_2_9  cone_dt_1_2_2_9_1  2.2648265519580018
    bori_1_2_9  cone_dt_1_2_2_9_2  1.3050350475781651
    bori_1_2_9  cone_dt_1_2_2_9_3  1.3050350475781616
    bori_1_2_9  cone_dt_1_2_2_9_4  2.2648265519579973
    bori_1_2_9  cone_dt_1_2_2_9_5  5.852692464745807
    bori_1_2_9  front_0_1_2_9_0  2.5714295348648806
    bori_1_2_9  front_0_1_2_9_1  6.108431154278277
    bori_1_2_9  front_0_1_2_9_2  5.6514963571810855
    bori_1_2_9  front_0_1_2_9_3  5.5744859037712535
    bori_1_2_9  front_0_1_2_9_4  5.882647929182872
    bori_1_2_9  front_0_1_2_9_5  2.060474546632063
    bori_1_2_10  ori_onehot_1_2  1
    bori_1_2_10  dyn_x_up_1_2_10  0.88
    bori_1_2_10  dyn_x_lo_1_2_10  1.32
    bori_1_2_10  dyn_y_up_1_2_10  1.642102355330306
    bori_1_2_10  dyn_y_lo_1_2_10  0.88
    bori_1_2_10  lead_x_up_1_2_10  0.44
    bori_1_2_10  lead_x_lo_1_2_10  0.66
    bori_1_2_10  lead_y_up_1_2_10  0.821051177665153
    bori_1_2_10  lead_y_lo_1_2_10  0.44
    bori_1_2_10  psi_def_1_2  -5.235987755982989
    bori_1_2_10  cone_1_2_2_10_0  4.632000000000001
    bori_1_2_10  cone_1_2_2_10_1  1.1547845998921829
    bori_1_2_10  cone_1_2_2_10_2  2.053660773548799
    bori_1_2_10  cone_1_2_2_10_3  2.6383930749406908
    bori_1_2_10  cone_1_2_2_10_4  2.8691329640438354
    bori_1_2_10  cone_1_2_2_10_5  5.164372326766397
    bori_1_2_10  cone_dt_1_2_2_10_0  4.742000000000001
    bori_1_2_10  cone_dt_1_2_2_10_1  1.3050350475781616
    bori_1_2_10  cone_dt_1_2_2_10_2  2.264826551957999
    bori_1_2_10  cone_dt_1_2_2_10_3  2.8810909488096774
    bori_1_2_10  cone_dt_1_2_2_10_4  3.1118308379128203
    bori_1_2_10  cone_dt_1_2_2_10_5  5.3951607100152605
    bori_1_2_10  front_0_1_2_10_0  2.501
    bori_1_2_10  front_0_1_2_10_1  5.559621531421499
    bori_1_2_10  front_0_1_2_10_2  5.897512301532628
    bori_1_2_10  front_0_1_2_10_3  6.022680275209266
    bori_1_2_10  front_0_1_2_10_4  5.926595461895206
    bori_1_2_10  front_0_1_2_10_5  1.6578466024691807
    bori_1_2_11  ori_onehot_1_2  1
    bori_1_2_11  dyn_x_up_1_2_11  0.88
    bori_1_2_11  dyn_x_lo_1_2_11  1.6421023553303058
    bori_1_2_11  dyn_y_up_1_2_11  1.3200000000000003
    bori_1_2_11  dyn_y_lo_1_2_11  0.88
    bori_1_2_11  lead_x_up_1_2_11  0.44
    bori_1_2_11  lead_x_lo_1_2_11  0.8210511776651529
    bori_1_2_11  lead_y_up_1_2_11  0.6600000000000001
    bori_1_2_11  lead_y_lo_1_2_11  0.44
    bori_1_2_11  psi_def_1_2  -5.759586531581287
    bori_1_2_11  cone_1_2_2_11_0  5.621904081496942
    bori_1_2_11  cone_1_2_2_11_1  2.638393074940694
    bori_1_2_11  cone_1_2_2_11_2  2.8691329640438354
    bori_1_2_11  cone_1_2_2_11_3  2.7301558987315433
    bori_1_2_11  cone_1_2_2_11_4  2.230932936334384
    bori_1_2_11  cone_1_2_2_11_5  3.3819999999999997
    bori_1_2_11  cone_dt_1_2_2_11_0  5.852692464745807
    bori_1_2_11  cone_dt_1_2_2_11_1  2.8810909488096756
    bori_1_2_11  cone_dt_1_2_2_11_2  3.11183083791282
    bori_1_2_11  cone_dt_1_2_2_11_3  2.9413216771407478
    bori_1_2_11  cone_dt_1_2_2_11_4  2.381183384020363
    bori_1_2_11  cone_dt_1_2_2_11_5  3.4920000000000004
    bori_1_2_11  front_0_1_2_11_0  3.3414295348648806
    bori_1_2_11  front_0_1_2_11_1  6.0078159028595115
    bori_1_2_11  front_0_1_2_11_2  5.94145983424496
    bori_1_2_11  front_0_1_2_11_3  5.659386017468304
    bori_1_2_11  front_0_1_2_11_4  5.180817316993848
    bori_1_2_11  front_0_1_2_11_5  0.8109999999999999
    bori_1_3_0  ori_onehot_1_3  1
    bori_1_3_0  cone_1_2_3_0_0  5.164372326766395
    bori_1_3_0  cone_1_2_3_0_1  2.730155898731542
    bori_1_3_0  cone_1_2_3_0_2  2.2309329363343866
    bori_1_3_0  cone_1_2_3_0_3  2.2309329363343844
    bori_1_3_0  cone_1_2_3_0_4  2.730155898731543
    bori_1_3_0  cone_1_2_3_0_5  5.1643723267663955
    bori_1_3_0  front_0_1_3_0_0  3.2865257242972152
    bori_1_3_0  front_0_1_3_0_1  5.441268147966065
    bori_1_3_0  front_0_1_3_0_2  4.977563819841362
    bori_1_3_0  front_0_1_3_0_3  4.776553483822484
    bori_1_3_0  front_0_1_3_0_4  4.851935662123826
    bori_1_3_0  front_0_1_3_0_5  1.9528466024691795
    bori_1_3_1  ori_onehot_1_3  1
    bori_1_3_1  psi_def_1_3  -0.5235987755982988
    bori_1_3_1  cone_1_2_3_1_0  3.382
    bori_1_3_1  cone_1_2_3_1_1  2.230932936334388
    bori_1_3_1  cone_1_2_3_1_2  2.7301558987315424
    bori_1_3_1  cone_1_2_3_1_3  2.8691329640438363
    bori_1_3_1  cone_1_2_3_1_4  2.6383930749406908
    bori_1_3_1  cone_1_2_3_1_5  5.621904081496943
    bori_1_3_1  front_0_1_3_1_0  2.351
    bori_1_3_1  front_0_1_3_1_1  4.776553483822482
    bori_1_3_1  front_0_1_3_1_2  4.851935662123827
    bori_1_3_1  front_0_1_3_1_3  4.785849364069293
    bori_1_3_1  front_0_1_3_1_4  4.582798261658527
    bori_1_3_1  front_0_1_3_1_5  2.5714295348648806
    bori_1_3_2  ori_onehot_1_3  1
    bori_1_3_2  psi_def_1_3  -1.0471975511965976
    bori_1_3_2  cone_1_2_3_2_0  5.164372326766395
    bori_1_3_2  cone_1_2_3_2_1  2.8691329640438363
    bori_1_3_2  cone_1_2_3_2_2  2.6383930749406925
    bori_1_3_2  cone_1_2_3_2_3  2.053660773548796
    bori_1_3_2  cone_1_2_3_2_4  1.1547845998921837
    bori_1_3_2  cone_1_2_3_2_5  4.632000000000001
    bori_1_3_2  front_0_1_3_2_0  2.9915257242972157
    bori_1_3_2  front_0_1_3_2_1  4.785849364069293
    bori_1_3_2  front_0_1_3_2_2  4.582798261658527
    bori_1_3_2  front_0_1_3_2_3  4.25661995196301
    bori_1_3_2  front_0_1_3_2_4  3.8295429477533482
    bori_1_3_2  front_0_1_3_2_5  2.501
    bori_1_3_3  ori_onehot_1_3  1
    bori_1_3_3  psi_def_1_3  -1.5707963267948966
    bori_1_3_3  cone_1_2_3_3_0  5.621904081496943
    bori_1_3_3  cone_1_2_3_3_1  2.053660773548796
    bori_1_3_3  cone_1_2_3_3_2  1.1547845998921837
    bori_1_3_3  cone_1_2_3_3_3  1.1547845998921855
    bori_1_3_3  cone_1_2_3_3_4  2.053660773548796
    bori_1_3_3  cone_1_2_3_3_5  5.621904081496944
    bori_1_3_3  front_0_1_3_3_0  2.830474546632063
    bori_1_3_3  front_0_1_3_3_1  4.25661995196301
    bori_1_3_3  front_0_1_3_3_2  3.829542947753347
    bori_1_3_3  front_0_1_3_3_3  3.906553401163177
    bori_1_3_3  front_0_1_3_3_4  4.482403177058414
    bori_1_3_3  front_0_1_3_3_5  3.3414295348648806
    bori_1_3_4  ori_onehot_1_3  1
    bori_1_3_4  psi_def_1_3  -2.0943951023931953
    bori_1_3_4  cone_1_2_3_4_0  4.632000000000001
    bori_1_3_4  cone_1_2_3_4_1  1.1547845998921895
    bori_1_3_4  cone_1_2_3_4_2  2.0536607735487964
    bori_1_3_4  cone_1_2_3_4_3  2.6383930749406934
    bori_1_3_4  cone_1_2_3_4_4  2.8691329640438363
    bori_1_3_4  cone_1_2_3_4_5  5.1643723267663955
    bori_1_3_4  front_0_1_3_4_0  1.9110000000000005
    bori_1_3_4  front_0_1_3_4_1  3.906553401163177
    bori_1_3_4  front_0_1_3_4_2  4.482403177058412
    bori_1_3_4  front_0_1_3_4_3  4.94196750477367
    bori_1_3_4  front_0_1_3_4_4  5.25392783484112
    bori_1_3_4  front_0_1_3_4_5  3.286525724297216
    bori_1_3_5  ori_onehot_1_3  1
    bori_1_3_5  psi_def_1_3  -2.6179938779914944
    bori_1_3_5  cone_1_2_3_5_0  5.621904081496943
    bori_1_3_5  cone_1_2_3_5_1  2.6383930749406943
    bori_1_3_5  cone_1_2_3_5_2  2.8691329640438346
    bori_1_3_5  cone_1_2_3_5_3  2.7301558987315433
    bori_1_3_5  cone_1_2_3_5_4  2.2309329363343795
    bori_1_3_5  cone_1_2_3_5_5  3.382
    bori_1_3_5  front_0_1_3_5_0  2.060474546632062
    bori_1_3_5  front_0_1_3_5_1  4.941967504773672
    bori_1_3_5  front_0_1_3_5_2  5.253927834841121
    bori_1_3_5  front_0_1_3_5_3  5.397024586305485
    bori_1_3_5  front_0_1_3_5_4  5.361505952033031
    bori_1_3_5  front_0_1_3_5_5  2.351
    bori_1_3_6  ori_onehot_1_3  1
    bori_1_3_6  psi_def_1_3  -3.141592653589793
    bori_1_3_6  cone_1_2_3_6_0  5.1643723267663955
    bori_1_3_6  cone_1_2_3_6_1  2.7301558987315437
    bori_1_3_6  cone_1_2_3_6_2  2.2309329363343813
    bori_1_3_6  cone_1_2_3_6_3  2.2309329363343857
    bori_1_3_6  cone_1_2_3_6_4  2.7301558987315446
    bori_1_3_6  cone_1_2_3_6_5  5.1643723267663955
    bori_1_3_6  front_0_1_3_6_0  1.6578466024691798
    bori_1_3_6  front_0_1_3_6_1  5.397024586305485
    bori_1_3_6  front_0_1_3_6_2  5.361505952033031
    bori_1_3_6  front_0_1_3_6_3  5.56251628805191
    bori_1_3_6  front_0_1_3_6_4  5.986357072147724
    bori_1_3_6  front_0_1_3_6_5  2.9915257242972157
    bori_1_3_7  ori_onehot_1_3  1
    bori_1_3_7  psi_def_1_3  -3.665191429188092
    bori_1_3_7  cone_1_2_3_7_0  3.382
    bori_1_3_7  cone_1_2_3_7_1  2.2309329363343884
    bori_1_3_7  cone_1_2_3_7_2  2.730155898731542
    bori_1_3_7  cone_1_2_3_7_3  2.8691329640438363
    bori_1_3_7  cone_1_2_3_7_4  2.63839307494069
    bori_1_3_7  cone_1_2_3_7_5  5.621904081496943
    bori_1_3_7  front_0_1_3_7_0  0.8109999999999999
    bori_1_3_7  front_0_1_3_7_1  5.56251628805191
    bori_1_3_7  front_0_1_3_7_2  5.986357072147724
    bori_1_3_7  front_0_1_3_7_3  6.191420435514551
    bori_1_3_7  front_0_1_3_7_4  6.163731648822173
    bori_1_3_7  front_0_1_3_7_5  2.830474546632063
    bori_1_3_8  ori_onehot_1_3  1
    bori_1_3_8  psi_def_1_3  -4.1887902047863905
    bori_1_3_8  cone_1_2_3_8_0  5.1643723267663955
    bori_1_3_8  cone_1_2_3_8_1  2.8691329640438363
    bori_1_3_8  cone_1_2_3_8_2  2.63839307494069
    bori_1_3_8  cone_1_2_3_8_3  2.0536607735488004
    bori_1_3_8  cone_1_2_3_8_4  1.1547845998921815
    bori_1_3_8  cone_1_2_3_8_5  4.632000000000001
    bori_1_3_8  front_0_1_3_8_0  1.952846602469179
    bori_1_3_8  front_0_1_3_8_1  6.191420435514551
    bori_1_3_8  front_0_1_3_8_2  6.163731648822173
    bori_1_3_8  front_0_1_3_8_3  5.905177657125794
    bori_1_3_8  front_0_1_3_8_4  5.433378487678847
    bori_1_3_8  front_0_1_3_8_5  1.9110000000000005
    bori_1_3_9  ori_onehot_1_3  1
    bori_1_3_9  psi_def_1_3  -4.71238898038469
    bori_1_3_9  cone_1_2_3_9_0  5.621904081496943
    bori_1_3_9  cone_1_2_3_9_1  2.053660773548801
    bori_1_3_9  cone_1_2_3_9_2  1.1547845998921868
    bori_1_3_9  cone_1_2_3_9_3  1.1547845998921904
    bori_1_3_9  cone_1_2_3_9_4  2.05366077354879
    bori_1_3_9  cone_1_2_3_9_5  5.621904081496942
    bori_1_3_9  front_0_1_3_9_0  2.5714295348648806
    bori_1_3_9  front_0_1_3_9_1  5.905177657125794
    bori_1_3_9  front_0_1_3_9_2  5.433378487678848
    bori_1_3_9  front_0_1_3_9_3  5.356368034269016
    bori_1_3_9  front_0_1_3_9_4  5.679394432030389
    bori_1_3_9  front_0_1_3_9_5  2.060474546632063
    bori_1_3_10  ori_onehot_1_3  1
    bori_1_3_10  psi_def_1_3  -5.235987755982989
    bori_1_3_10  cone_1_2_3_10_0  4.632000000000001
    bori_1_3_10  cone_1_2_3_10_1  1.1547845998921829
    bori_1_3_10  cone_1_2_3_10_2  2.053660773548799
    bori_1_3_10  cone_1_2_3_10_3  2.6383930749406908
    bori_1_3_10  cone_1_2_3_10_4  2.8691329640438354
    bori_1_3_10  cone_1_2_3_10_5  5.164372326766397
    bori_1_3_10  front_0_1_3_10_0  2.501
    bori_1_3_10  front_0_1_3_10_1  5.356368034269016
    bori_1_3_10  front_0_1_3_10_2  5.67939443203039
    bori_1_3_10  front_0_1_3_10_3  5.804562405707028
    bori_1_3_10  front_0_1_3_10_4  5.723341964742723
    bori_1_3_10  front_0_1_3_10_5  1.6578466024691807
    bori_1_3_11  ori_onehot_1_3  1
    bori_1_3_11  psi_def_1_3  -5.759586531581287
    bori_1_3_11  cone_1_2_3_11_0  5.621904081496942
    bori_1_3_11  cone_1_2_3_11_1  2.638393074940694
    bori_1_3_11  cone_1_2_3_11_2  2.8691329640438354
    bori_1_3_11  cone_1_2_3_11_3  2.7301558987315433
    bori_1_3_11  cone_1_2_3_11_4  2.230932936334384
    bori_1_3_11  cone_1_2_3_11_5  3.3819999999999997
    bori_1_3_11  front_0_1_3_11_0  3.3414295348648806
    bori_1_3_11  front_0_1_3_11_1  5.804562405707029
    bori_1_3_11  front_0_1_3_11_2  5.723341964742723
    bori_1_3_11  front_0_1_3_11_3  5.441268147966065
    bori_1_3_11  front_0_1_3_11_4  4.9775638198413645
    bori_1_3_11  front_0_1_3_11_5  0.8109999999999999
    MARKER0003  'MARKER'  'INTEND'
    a_1_0     sigma_def_1_0  -8
    a_1_0     speed_update_1_0  -4
    a_1_0     aabs_p_1_0  -1
    a_1_0     aabs_n_1_0  1
    sigma_1_0  sigma_def_1_0  1
    sigma_1_0  dyn_x_up_1_0_6  1
    sigma_1_0  dyn_x_lo_1_0_6  -1
    dx_1_0    dx_def_1_0  1
    dx_1_0    dyn_x_up_1_0_6  1
    dx_1_0    dyn_x_lo_1_0_6  -1
    dy_1_0    dy_def_1_0  1
    dy_1_0    dyn_y_up_1_0_6  1
    dy_1_0    dyn_y_lo_1_0_6  -1
    a_1_1     sigma_def_1_1  -8
    a_1_1     speed_update_1_1  -4
    a_1_1     aabs_p_1_1  -1
    a_1_1     aabs_n_1_1  1
    sigma_1_1  sigma_def_1_1  1
    sigma_1_1  dyn_x_up_1_1_0  -1
    sigma_1_1  dyn_x_lo_1_1_0  1
    sigma_1_1  dyn_x_up_1_1_1  -0.8660254037844387
    sigma_1_1  dyn_x_lo_1_1_1  0.8660254037844387
    sigma_1_1  dyn_y_up_1_1_1  -0.49999999999999994
    sigma_1_1  dyn_y_lo_1_1_1  0.49999999999999994
    sigma_1_1  dyn_x_up_1_1_2  -0.5000000000000001
    sigma_1_1  dyn_x_lo_1_1_2  0.5000000000000001
    sigma_1_1  dyn_y_up_1_1_2  -0.8660254037844386
    sigma_1_1  dyn_y_lo_1_1_2  0.8660254037844386
    sigma_1_1  dyn_y_up_1_1_3  -1
    sigma_1_1  dyn_y_lo_1_1_3  1
    sigma_1_1  dyn_x_up_1_1_4  0.4999999999999998
    sigma_1_1  dyn_x_lo_1_1_4  -0.4999999999999998
    sigma_1_1  dyn_y_up_1_1_4  -0.8660254037844387
    sigma_1_1  dyn_y_lo_1_1_4  0.8660254037844387
    sigma_1_1  dyn_x_up_1_1_5  0.8660254037844387
    sigma_1_1  dyn_x_lo_1_1_5  -0.8660254037844387
    sigma_1_1  dyn_y_up_1_1_5  -0.49999999999999994
    sigma_1_1  dyn_y_lo_1_1_5  0.49999999999999994
    sigma_1_1  dyn_x_up_1_1_6  1
    sigma_1_1  dyn_x_lo_1_1_6  -1
    sigma_1_1  dyn_x_up_1_1_7  0.8660254037844388
    sigma_1_1  dyn_x_lo_1_1_7  -0.8660254037844388
    sigma_1_1  dyn_y_up_1_1_7  0.4999999999999997
    sigma_1_1  dyn_y_lo_1_1_7  -0.4999999999999997
    sigma_1_1  dyn_x_up_1_1_8  0.5000000000000004
    sigma_1_1  dyn_x_lo_1_1_8  -0.5000000000000004
    sigma_1_1  dyn_y_up_1_1_8  0.8660254037844384
    sigma_1_1  dyn_y_lo_1_1_8  -0.8660254037844384
    sigma_1_1  dyn_y_up_1_1_9  1
    sigma_1_1  dyn_y_lo_1_1_9  -1
    sigma_1_1  dyn_x_up_1_1_10  -0.5000000000000001
    sigma_1_1  dyn_x_lo_1_1_10  0.5000000000000001
    sigma_1_1  dyn_y_up_1_1_10  0.8660254037844386
    sigma_1_1  dyn_y_lo_1_1_10  -0.8660254037844386
    sigma_1_1  dyn_x_up_1_1_11  -0.8660254037844384
    sigma_1_1  dyn_x_lo_1_1_11  0.8660254037844384
    sigma_1_1  dyn_y_up_1_1_11  0.5000000000000004
    sigma_1_1  dyn_y_lo_1_1_11  -0.5000000000000004
    dx_1_1    dx_def_1_1  1
    dx_1_1    dyn_x_up_1_1_0  1
    dx_1_1    dyn_x_lo_1_1_0  -1
    dx_1_1    dyn_x_up_1_1_1  1
    dx_1_1    dyn_x_lo_1_1_1  -1
    dx_1_1    dyn_x_up_1_1_2  1
    dx_1_1    dyn_x_lo_1_1_2  -1
    dx_1_1    dyn_x_up_1_1_3  1
    dx_1_1    dyn_x_lo_1_1_3  -1
    dx_1_1    dyn_x_up_1_1_4  1
    dx_1_1    dyn_x_lo_1_1_4  -1
    dx_1_1    dyn_x_up_1_1_5  1
    dx_1_1    dyn_x_lo_1_1_5  -1
    dx_1_1    dyn_x_up_1_1_6  1
    dx_1_1    dyn_x_lo_1_1_6  -1
    dx_1_1    dyn_x_up_1_1_7  1
    dx_1_1    dyn_x_lo_1_1_7  -1
    dx_1_1    dyn_x_up_1_1_8  1
    dx_1_1    dyn_x_lo_1_1_8  -1
    dx_1_1    dyn_x_up_1_1_9  1
    dx_1_1    dyn_x_lo_1_1_9  -1
    dx_1_1    dyn_x_up_1_1_10  1
    dx_1_1    dyn_x_lo_1_1_10  -1
    dx_1_1    dyn_x_up_1_1_11  1
    dx_1_1    dyn_x_lo_1_1_11  -1
    dy_1_1    dy_def_1_1  1
    dy_1_1    dyn_y_up_1_1_0  1
    dy_1_1    dyn_y_lo_1_1_0  -1
    dy_1_1    dyn_y_up_1_1_1  1
    dy_1_1    dyn_y_lo_1_1_1  -1
    dy_1_1    dyn_y_up_1_1_2  1
    dy_1_1    dyn_y_lo_1_1_2  -1
    dy_1_1    dyn_y_up_1_1_3  1
    dy_1_1    dyn_y_lo_1_1_3  -1
    dy_1_1    dyn_y_up_1_1_4  1
    dy_1_1    dyn_y_lo_1_1_4  -1
    dy_1_1    dyn_y_up_1_1_5  1
    dy_1_1    dyn_y_lo_1_1_5  -1
    dy_1_1    dyn_y_up_1_1_6  1
    dy_1_1    dyn_y_lo_1_1_6  -1
    dy_1_1    dyn_y_up_1_1_7  1
    dy_1_1    dyn_y_lo_1_1_7  -1
    dy_1_1    dyn_y_up_1_1_8  1
    dy_1_1    dyn_y_lo_1_1_8  -1
    dy_1_1    dyn_y_up_1_1_9  1
    dy_1_1    dyn_y_lo_1_1_9  -1
    dy_1_1    dyn_y_up_1_1_10  1
    dy_1_1    dyn_y_lo_1_1_10  -1
    dy_1_1    dyn_y_up_1_1_11  1
    dy_1_1    dyn_y_lo_1_1_11  -1
    a_1_2     sigma_def_1_2  -8
    a_1_2     speed_update_1_2  -4
    a_1_2     aabs_p_1_2  -1
    a_1_2     aabs_n_1_2  1
    sigma_1_2  sigma_def_1_2  1
    sigma_1_2  dyn_x_up_1_2_0  -1
    sigma_1_2  dyn_x_lo_1_2_0  1
    sigma_1_2  dyn_x_up_1_2_1  -0.8660254037844387
    sigma_1_2  dyn_x_lo_1_2_1  0.8660254037844387
    sigma_1_2  dyn_y_up_1_2_1  -0.49999999999999994
    sigma_1_2  dyn_y_lo_1_2_1  0.49999999999999994
    sigma_1_2  dyn_x_up_1_2_2  -0.5000000000000001
    sigma_1_2  dyn_x_lo_1_2_2  0.5000000000000001
    sigma_1_2  dyn_y_up_1_2_2  -0.8660254037844386
    sigma_1_2  dyn_y_lo_1_2_2  0.8660254037844386
    sigma_1_2  dyn_y_up_1_2_3  -1
    sigma_1_2  dyn_y_lo_1_2_3  1
    sigma_1_2  dyn_x_up_1_2_4  0.4999999999999998
    sigma_1_2  dyn_x_lo_1_2_4  -0.4999999999999998
    sigma_1_2  dyn_y_up_1_2_4  -0.8660254037844387
    sigma_1_2  dyn_y_lo_1_2_4  0.8660254037844387
    sigma_1_2  dyn_x_up_1_2_5  0.8660254037844387
    sigma_1_2  dyn_x_lo_1_2_5  -0.8660254037844387
    sigma_1_2  dyn_y_up_1_2_5  -0.49999999999999994
    sigma_1_2  dyn_y_lo_1_2_5  0.49999999999999994
    sigma_1_2  dyn_x_up_1_2_6  1
    sigma_1_2  dyn_x_lo_1_2_6  -1
    sigma_1_2  dyn_x_up_1_2_7  0.8660254037844388
    sigma_1_2  dyn_x_lo_1_2_7  -0.8660254037844388
    sigma_1_2  dyn_y_up_1_2_7  0.4999999999999997
    sigma_1_2  dyn_y_lo_1_2_7  -0.4999999999999997
    sigma_1_2  dyn_x_up_1_2_8  0.5000000000000004
    sigma_1_2  dyn_x_lo_1_2_8  -0.5000000000000004
    sigma_1_2  dyn_y_up_1_2_8  0.8660254037844384
    sigma_1_2  dyn_y_lo_1_2_8  -0.8660254037844384
    sigma_1_2  dyn_y_up_1_2_9  1
    sigma_1_2  dyn_y_lo_1_2_9  -1
    sigma_1_2  dyn_x_up_1_2_10  -0.5000000000000001
    sigma_1_2  dyn_x_lo_1_2_10  0.5000000000000001
    sigma_1_2  dyn_y_up_1_2_10  0.8660254037844386
    sigma_1_2  dyn_y_lo_1_2_10  -0.8660254037844386
    sigma_1_2  dyn_x_up_1_2_11  -0.8660254037844384
    sigma_1_2  dyn_x_lo_1_2_11  0.8660254037844384
    sigma_1_2  dyn_y_up_1_2_11  0.5000000000000004
    sigma_1_2  dyn_y_lo_1_2_11  -0.5000000000000004
    dx_1_2    dx_def_1_2  1
    dx_1_2    dyn_x_up_1_2_0  1
    dx_1_2    dyn_x_lo_1_2_0  -1
    dx_1_2    dyn_x_up_1_2_1  1
    dx_1_2    dyn_x_lo_1_2_1  -1
    dx_1_2    dyn_x_up_1_2_2  1
    dx_1_2    dyn_x_lo_1_2_2  -1
    dx_1_2    dyn_x_up_1_2_3  1
    dx_1_2    dyn_x_lo_1_2_3  -1
    dx_1_2    dyn_x_up_1_2_4  1
    dx_1_2    dyn_x_lo_1_2_4  -1
    dx_1_2    dyn_x_up_1_2_5  1
    dx_1_2    dyn_x_lo_1_2_5  -1
    dx_1_2    dyn_x_up_1_2_6  1
    dx_1_2    dyn_x_lo_1_2_6  -1
    dx_1_2    dyn_x_up_1_2_7  1
    dx_1_2    dyn_x_lo_1_2_7  -1
    dx_1_2    dyn_x_up_1_2_8  1
    dx_1_2    dyn_x_lo_1_2_8  -1
    dx_1_2    dyn_x_up_1_2_9  1
    dx_1_2    dyn_x_lo_1_2_9  -1
    dx_1_2    dyn_x_up_1_2_10  1
    dx_1_2    dyn_x_lo_1_2_10  -1
    dx_1_2    dyn_x_up_1_2_11  1
    dx_1_2    dyn_x_lo_1_2_11  -1
    dy_1_2    dy_def_1_2  1
    dy_1_2    dyn_y_up_1_2_0  1
    dy_1_2    dyn_y_lo_1_2_0  -1
    dy_1_2    dyn_y_up_1_2_1  1
    dy_1_2    dyn_y_lo_1_2_1  -1
    dy_1_2    dyn_y_up_1_2_2  1
    dy_1_2    dyn_y_lo_1_2_2  -1
    dy_1_2    dyn_y_up_1_2_3  1
    dy_1_2    dyn_y_lo_1_2_3  -1
    dy_1_2    dyn_y_up_1_2_4  1
    dy_1_2    dyn_y_lo_1_2_4  -1
    dy_1_2    dyn_y_up_1_2_5  1
    dy_1_2    dyn_y_lo_1_2_5  -1
    dy_1_2    dyn_y_up_1_2_6  1
    dy_1_2    dyn_y_lo_1_2_6  -1
    dy_1_2    dyn_y_up_1_2_7  1
    dy_1_2    dyn_y_lo_1_2_7  -1
    dy_1_2    dyn_y_up_1_2_8  1
    dy_1_2    dyn_y_lo_1_2_8  -1
    dy_1_2    dyn_y_up_1_2_9  1
    dy_1_2    dyn_y_lo_1_2_9  -1
    dy_1_2    dyn_y_up_1_2_10  1
    dy_1_2    dyn_y_lo_1_2_10  -1
    dy_1_2    dyn_y_up_1_2_11  1
    dy_1_2    dyn_y_lo_1_2_11  -1
    rx_2_0    dx_def_2_0  1
    rx_2_0    cone_0_2_0_8_0  -0.4999999999999998
    rx_2_0    cone_dt_1_2_0_6_5  0.4687500000000001
    ry_2_0    dy_def_2_0  1
    ry_2_0    cone_0_2_0_8_0  0.8660254037844387
    ry_2_0    cone_dt_1_2_0_6_5  -0.8118988160479111
    xi_2_0    sigma_def_2_0  -4
    xi_2_0    speed_update_2_0  -1
    rx_2_1    dx_def_2_0  -1
    rx_2_1    dx_def_2_1  1
    rx_2_1    cone_0_2_1_0_0  -0.4999999999999998
    rx_2_1    cone_0_2_1_0_1  0.9238795325112872
    rx_2_1    cone_0_2_1_0_5  -0.4999999999999998
    rx_2_1    cone_0_2_1_1_5  -0.8660254037844385
    rx_2_1    cone_0_2_1_2_0  0.4999999999999999
    rx_2_1    cone_0_2_1_2_5  -1
    rx_2_1    cone_0_2_1_3_0  0.8660254037844387
    rx_2_1    cone_0_2_1_3_5  -0.8660254037844385
    rx_2_1    cone_0_2_1_4_0  1
    rx_2_1    cone_0_2_1_4_5  -0.5000000000000003
    rx_2_1    cone_0_2_1_5_0  0.8660254037844384
    rx_2_1    cone_0_2_1_5_3  -0.9238795325112863
    rx_2_1    cone_0_2_1_5_4  -0.9914448613738107
    rx_2_1    cone_0_2_1_6_0  0.4999999999999998
    rx_2_1    cone_0_2_1_6_1  -0.9238795325112864
    rx_2_1    cone_0_2_1_6_2  -0.9914448613738106
    rx_2_1    cone_0_2_1_6_3  -0.9914448613738105
    rx_2_1    cone_0_2_1_6_4  -0.9238795325112864
    rx_2_1    cone_0_2_1_6_5  0.5000000000000002
    rx_2_1    cone_0_2_1_7_1  -0.9914448613738103
    rx_2_1    cone_0_2_1_7_2  -0.9238795325112867
    rx_2_1    cone_0_2_1_7_3  -0.793353340291236
    rx_2_1    cone_0_2_1_7_4  -0.6087614290087191
    rx_2_1    cone_0_2_1_7_5  0.8660254037844384
    rx_2_1    cone_0_2_1_8_0  -0.4999999999999998
    rx_2_1    cone_0_2_1_8_1  -0.793353340291236
    rx_2_1    cone_0_2_1_8_2  -0.6087614290087194
    rx_2_1    cone_0_2_1_8_3  -0.3826834323650912
    rx_2_1    cone_0_2_1_8_4  -0.13052619222005
    rx_2_1    cone_0_2_1_8_5  1
    rx_2_1    cone_0_2_1_9_0  -0.8660254037844384
    rx_2_1    cone_0_2_1_9_1  -0.3826834323650911
    rx_2_1    cone_0_2_1_9_2  -0.13052619222005146
    rx_2_1    cone_0_2_1_9_3  0.13052619222005224
    rx_2_1    cone_0_2_1_9_4  0.38268343236508773
    rx_2_1    cone_0_2_1_9_5  0.8660254037844389
    rx_2_1    cone_0_2_1_10_0  -1
    rx_2_1    cone_0_2_1_10_1  0.13052619222005038
    rx_2_1    cone_0_2_1_10_2  0.3826834323650908
    rx_2_1    cone_0_2_1_10_3  0.6087614290087194
    rx_2_1    cone_0_2_1_10_4  0.7933533402912352
    rx_2_1    cone_0_2_1_10_5  0.5000000000000006
    rx_2_1    cone_0_2_1_11_0  -0.8660254037844389
    rx_2_1    cone_0_2_1_11_1  0.6087614290087217
    rx_2_1    cone_0_2_1_11_2  0.7933533402912338
    rx_2_1    cone_0_2_1_11_3  0.9238795325112863
    rx_2_1    cone_1_2_1_0_0  -0.4999999999999998
    rx_2_1    cone_1_2_1_0_1  0.9238795325112872
    rx_2_1    cone_1_2_1_0_2  0.9914448613738103
    rx_2_1    cone_1_2_1_0_3  0.9914448613738105
    rx_2_1    cone_1_2_1_0_4  0.9238795325112862
    rx_2_1    cone_1_2_1_0_5  -0.4999999999999998
    rx_2_1    cone_1_2_1_1_1  0.9914448613738104
    rx_2_1    cone_1_2_1_1_2  0.9238795325112868
    rx_2_1    cone_1_2_1_1_3  0.7933533402912355
    rx_2_1    cone_1_2_1_1_4  0.60876142900872
    rx_2_1    cone_1_2_1_1_5  -0.8660254037844385
    rx_2_1    cone_1_2_1_2_0  0.4999999999999999
    rx_2_1    cone_1_2_1_2_1  0.7933533402912355
    rx_2_1    cone_1_2_1_2_2  0.6087614290087204
    rx_2_1    cone_1_2_1_2_3  0.38268343236509
    rx_2_1    cone_1_2_1_2_4  0.13052619222005055
    rx_2_1    cone_1_2_1_2_5  -1
    rx_2_1    cone_1_2_1_3_0  0.8660254037844387
    rx_2_1    cone_1_2_1_3_1  0.3826834323650899
    rx_2_1    cone_1_2_1_3_2  0.13052619222005074
    rx_2_1    cone_1_2_1_3_3  -0.1305261922200512
    rx_2_1    cone_1_2_1_3_4  -0.3826834323650898
    rx_2_1    cone_1_2_1_3_5  -0.8660254037844385
    rx_2_1    cone_1_2_1_4_0  1
    rx_2_1    cone_1_2_1_4_1  -0.13052619222005235
    rx_2_1    cone_1_2_1_4_2  -0.3826834323650897
    rx_2_1    cone_1_2_1_4_3  -0.6087614290087208
    rx_2_1    cone_1_2_1_4_4  -0.793353340291235
    rx_2_1    cone_1_2_1_4_5  -0.5000000000000003
    rx_2_1    cone_1_2_1_5_0  0.8660254037844384
    rx_2_1    cone_1_2_1_5_1  -0.6087614290087211
    rx_2_1    cone_1_2_1_5_2  -0.7933533402912353
    rx_2_1    cone_1_2_1_5_3  -0.9238795325112863
    rx_2_1    cone_1_2_1_5_4  -0.9914448613738107
    rx_2_1    cone_1_2_1_6_0  0.4999999999999998
    rx_2_1    cone_1_2_1_6_1  -0.9238795325112864
    rx_2_1    cone_1_2_1_6_2  -0.9914448613738106
    rx_2_1    cone_1_2_1_6_3  -0.9914448613738105
    rx_2_1    cone_1_2_1_6_4  -0.9238795325112864
    rx_2_1    cone_1_2_1_6_5  0.5000000000000002
    rx_2_1    cone_1_2_1_7_1  -0.9914448613738103
    rx_2_1    cone_1_2_1_7_2  -0.9238795325112867
    rx_2_1    cone_1_2_1_7_3  -0.793353340291236
    rx_2_1    cone_1_2_1_7_4  -0.6087614290087191
    rx_2_1    cone_1_2_1_7_5  0.8660254037844384
    rx_2_1    cone_1_2_1_8_0  -0.4999999999999998
    rx_2_1    cone_1_2_1_8_1  -0.793353340291236
    rx_2_1    cone_1_2_1_8_2  -0.6087614290087194
    rx_2_1    cone_1_2_1_8_3  -0.3826834323650912
    rx_2_1    cone_1_2_1_8_4  -0.13052619222005
    rx_2_1    cone_1_2_1_8_5  1
    rx_2_1    cone_1_2_1_9_0  -0.8660254037844384
    rx_2_1    cone_1_2_1_9_1  -0.3826834323650911
    rx_2_1    cone_1_2_1_9_2  -0.13052619222005146
    rx_2_1    cone_1_2_1_9_3  0.13052619222005224
    rx_2_1    cone_1_2_1_9_4  0.38268343236508773
    rx_2_1    cone_1_2_1_9_5  0.8660254037844389
    rx_2_1    cone_1_2_1_10_0  -1
    rx_2_1    cone_1_2_1_10_1  0.13052619222005038
    rx_2_1    cone_1_2_1_10_2  0.3826834323650908
    rx_2_1    cone_1_2_1_10_3  0.6087614290087194
    rx_2_1    cone_1_2_1_10_4  0.7933533402912352
    rx_2_1    cone_1_2_1_10_5  0.5000000000000006
    rx_2_1    cone_1_2_1_11_0  -0.8660254037844389
    rx_2_1    cone_1_2_1_11_1  0.6087614290087217
    rx_2_1    cone_1_2_1_11_2  0.7933533402912338
    rx_2_1    cone_1_2_1_11_3  0.9238795325112863
    rx_2_1    cone_1_2_1_11_4  0.9914448613738105
    rx_2_1    cone_dt_1_2_0_6_5  0.03125000000000001
    rx_2_1    cone_dt_1_2_1_0_0  -0.46874999999999994
    rx_2_1    cone_dt_1_2_1_0_1  0.8661370617293315
    rx_2_1    cone_dt_1_2_1_0_2  0.9294795575379472
    rx_2_1    cone_dt_1_2_1_0_3  0.9294795575379474
    rx_2_1    cone_dt_1_2_1_0_4  0.8661370617293314
    rx_2_1    cone_dt_1_2_1_0_5  -0.46874999999999994
    rx_2_1    cone_dt_1_2_1_1_1  0.9294795575379472
    rx_2_1    cone_dt_1_2_1_1_2  0.8661370617293315
    rx_2_1    cone_dt_1_2_1_1_3  0.743768756523033
    rx_2_1    cone_dt_1_2_1_1_4  0.5707138396956757
    rx_2_1    cone_dt_1_2_1_1_5  -0.8118988160479111
    rx_2_1    cone_dt_1_2_1_2_0  0.46874999999999994
    rx_2_1    cone_dt_1_2_1_2_1  0.743768756523033
    rx_2_1    cone_dt_1_2_1_2_2  0.5707138396956757
    rx_2_1    cone_dt_1_2_1_2_3  0.35876571784227174
    rx_2_1    cone_dt_1_2_1_2_4  0.12236830520629864
    rx_2_1    cone_dt_1_2_1_2_5  -0.9375
    rx_2_1    cone_dt_1_2_1_3_0  0.8118988160479113
    rx_2_1    cone_dt_1_2_1_3_1  0.3587657178422717
    rx_2_1    cone_dt_1_2_1_3_2  0.12236830520629817
    rx_2_1    cone_dt_1_2_1_3_3  -0.12236830520629804
    rx_2_1    cone_dt_1_2_1_3_4  -0.35876571784227235
    rx_2_1    cone_dt_1_2_1_3_5  -0.811898816047911
    rx_2_1    cone_dt_1_2_1_4_0  0.9375
    rx_2_1    cone_dt_1_2_1_4_1  -0.12236830520629814
    rx_2_1    cone_dt_1_2_1_4_2  -0.35876571784227174
    rx_2_1    cone_dt_1_2_1_4_3  -0.5707138396956755
    rx_2_1    cone_dt_1_2_1_4_4  -0.7437687565230329
    rx_2_1    cone_dt_1_2_1_4_5  -0.46875000000000033
    rx_2_1    cone_dt_1_2_1_5_0  0.811898816047911
    rx_2_1    cone_dt_1_2_1_5_1  -0.5707138396956758
    rx_2_1    cone_dt_1_2_1_5_2  -0.7437687565230329
    rx_2_1    cone_dt_1_2_1_5_3  -0.8661370617293315
    rx_2_1    cone_dt_1_2_1_5_4  -0.9294795575379474
    rx_2_1    cone_dt_1_2_1_6_0  0.46874999999999994
    rx_2_1    cone_dt_1_2_1_6_1  -0.8661370617293315
    rx_2_1    cone_dt_1_2_1_6_2  -0.9294795575379474
    rx_2_1    cone_dt_1_2_1_6_3  -0.9294795575379472
    rx_2_1    cone_dt_1_2_1_6_4  -0.8661370617293314
    rx_2_1    cone_dt_1_2_1_6_5  0.4687500000000001
    rx_2_1    cone_dt_1_2_1_7_1  -0.9294795575379472
    rx_2_1    cone_dt_1_2_1_7_2  -0.8661370617293312
    rx_2_1    cone_dt_1_2_1_7_3  -0.7437687565230334
    rx_2_1    cone_dt_1_2_1_7_4  -0.5707138396956758
    rx_2_1    cone_dt_1_2_1_7_5  0.811898816047911
    rx_2_1    cone_dt_1_2_1_8_0  -0.4687499999999998
    rx_2_1    cone_dt_1_2_1_8_1  -0.7437687565230334
    rx_2_1    cone_dt_1_2_1_8_2  -0.5707138396956758
    rx_2_1    cone_dt_1_2_1_8_3  -0.3587657178422718
    rx_2_1    cone_dt_1_2_1_8_4  -0.1223683052062983
    rx_2_1    cone_dt_1_2_1_8_5  0.9375
    rx_2_1    cone_dt_1_2_1_9_0  -0.811898816047911
    rx_2_1    cone_dt_1_2_1_9_1  -0.3587657178422719
    rx_2_1    cone_dt_1_2_1_9_2  -0.12236830520629897
    rx_2_1    cone_dt_1_2_1_9_3  0.12236830520629824
    rx_2_1    cone_dt_1_2_1_9_4  0.3587657178422708
    rx_2_1    cone_dt_1_2_1_9_5  0.8118988160479116
    rx_2_1    cone_dt_1_2_1_10_0  -0.9375
    rx_2_1    cone_dt_1_2_1_10_1  0.12236830520629824
    rx_2_1    cone_dt_1_2_1_10_2  0.3587657178422713
    rx_2_1    cone_dt_1_2_1_10_3  0.5707138396956755
    rx_2_1    cone_dt_1_2_1_10_4  0.7437687565230326
    rx_2_1    cone_dt_1_2_1_10_5  0.46875000000000044
    rx_2_1    cone_dt_1_2_1_11_0  -0.8118988160479116
    rx_2_1    cone_dt_1_2_1_11_1  0.5707138396956749
    rx_2_1    cone_dt_1_2_1_11_2  0.7437687565230324
    rx_2_1    cone_dt_1_2_1_11_3  0.8661370617293314
    rx_2_1    cone_dt_1_2_1_11_4  0.9294795575379471
    rx_2_1    los_0_2_0_1_6_1  1
    rx_2_1    los_dt_0_2_0_1_6_1  0.9375
    rx_2_1    los_0_2_0_1_7_1  0.8660254037844388
    rx_2_1    los_dt_0_2_0_1_7_1  0.8118988160479114
    rx_2_1    los_0_2_0_1_8_1  0.5000000000000004
    rx_2_1    los_dt_0_2_0_1_8_1  0.46875000000000044
    rx_2_1    los_1_2_0_1_0_1  -1
    rx_2_1    los_dt_1_2_0_1_0_1  -0.9375
    rx_2_1    los_1_2_0_1_1_1  -0.8660254037844387
    rx_2_1    los_dt_1_2_0_1_1_1  -0.8118988160479113
    rx_2_1    los_1_2_0_1_2_1  -0.5000000000000001
    rx_2_1    los_dt_1_2_0_1_2_1  -0.4687500000000001
    rx_2_1    los_1_2_0_1_4_1  0.4999999999999998
    rx_2_1    los_dt_1_2_0_1_4_1  0.4687499999999998
    rx_2_1    los_1_2_0_1_5_1  0.8660254037844387
    rx_2_1    los_dt_1_2_0_1_5_1  0.8118988160479113
    rx_2_1    los_1_2_0_1_6_1  1
    rx_2_1    los_dt_1_2_0_1_6_1  0.9375
    rx_2_1    los_1_2_0_1_7_1  0.8660254037844388
    rx_2_1    los_dt_1_2_0_1_7_1  0.8118988160479114
    rx_2_1    los_1_2_0_1_8_1  0.5000000000000004
    rx_2_1    los_dt_1_2_0_1_8_1  0.46875000000000044
    rx_2_1    los_1_2_0_1_10_1  -0.5000000000000001
    rx_2_1    los_dt_1_2_0_1_10_1  -0.4687500000000001
    rx_2_1    los_1_2_0_1_11_1  -0.8660254037844384
    rx_2_1    los_dt_1_2_0_1_11_1  -0.811898816047911
    rx_2_1    los_0_2_1_1_0_1  -1
    rx_2_1    los_dt_0_2_1_1_0_1  -0.9375
    rx_2_1    los_0_2_1_1_1_1  -0.8660254037844387
    rx_2_1    los_dt_0_2_1_1_1_1  -0.8118988160479113
    rx_2_1    los_0_2_1_1_2_1  -0.5000000000000001
    rx_2_1    los_dt_0_2_1_1_2_1  -0.4687500000000001
    rx_2_1    los_0_2_1_1_4_1  0.4999999999999998
    rx_2_1    los_dt_0_2_1_1_4_1  0.4687499999999998
    rx_2_1    los_0_2_1_1_11_1  -0.8660254037844384
    rx_2_1    los_dt_0_2_1_1_11_1  -0.811898816047911
    rx_2_1    los_1_2_1_1_0_1  -1
    rx_2_1    los_dt_1_2_1_1_0_1  -0.9375
    rx_2_1    los_1_2_1_1_1_1  -0.8660254037844387
    rx_2_1    los_dt_1_2_1_1_1_1  -0.8118988160479113
    rx_2_1    los_1_2_1_1_2_1  -0.5000000000000001
    rx_2_1    los_dt_1_2_1_1_2_1  -0.4687500000000001
    rx_2_1    los_1_2_1_1_4_1  0.4999999999999998
    rx_2_1    los_dt_1_2_1_1_4_1  0.4687499999999998
    rx_2_1    los_1_2_1_1_5_1  0.8660254037844387
    rx_2_1    los_dt_1_2_1_1_5_1  0.8118988160479113
    rx_2_1    los_1_2_1_1_6_1  1
    rx_2_1    los_dt_1_2_1_1_6_1  0.9375
    rx_2_1    los_1_2_1_1_7_1  0.8660254037844388
    rx_2_1    los_dt_1_2_1_1_7_1  0.8118988160479114
    rx_2_1    los_1_2_1_1_8_1  0.5000000000000004
    rx_2_1    los_dt_1_2_1_1_8_1  0.46875000000000044
    rx_2_1    los_1_2_1_1_10_1  -0.5000000000000001
    rx_2_1    los_dt_1_2_1_1_10_1  -0.4687500000000001
    rx_2_1    los_1_2_1_1_11_1  -0.8660254037844384
    rx_2_1    los_dt_1_2_1_1_11_1  -0.811898816047911
    rx_2_1    los_0_2_2_1_0_1  -1
    rx_2_1    los_dt_0_2_2_1_0_1  -0.9375
    rx_2_1    los_0_2_2_1_1_1  -0.8660254037844387
    rx_2_1    los_dt_0_2_2_1_1_1  -0.8118988160479113
    rx_2_1    los_0_2_2_1_2_1  -0.5000000000000001
    rx_2_1    los_dt_0_2_2_1_2_1  -0.4687500000000001
    rx_2_1    los_0_2_2_1_10_1  -0.5000000000000001
    rx_2_1    los_dt_0_2_2_1_10_1  -0.4687500000000001
    rx_2_1    los_0_2_2_1_11_1  -0.8660254037844384
    rx_2_1    los_dt_0_2_2_1_11_1  -0.811898816047911
    rx_2_1    los_0_2_2_1_13_1  -0.9783497031189411
    rx_2_1    los_dt_0_2_2_1_13_1  -0.9172028466740073
    rx_2_1    los_1_2_2_1_0_1  -1
    rx_2_1    los_dt_1_2_2_1_0_1  -0.9375
    rx_2_1    los_1_2_2_1_1_1  -0.8660254037844387
    rx_2_1    los_dt_1_2_2_1_1_1  -0.8118988160479113
    rx_2_1    los_1_2_2_1_2_1  -0.5000000000000001
    rx_2_1    los_dt_1_2_2_1_2_1  -0.4687500000000001
    rx_2_1    los_1_2_2_1_5_1  0.8660254037844387
    rx_2_1    los_dt_1_2_2_1_5_1  0.8118988160479113
    rx_2_1    los_1_2_2_1_6_1  1
    rx_2_1    los_dt_1_2_2_1_6_1  0.9375
    rx_2_1    los_1_2_2_1_7_1  0.8660254037844388
    rx_2_1    los_dt_1_2_2_1_7_1  0.8118988160479114
    rx_2_1    los_1_2_2_1_8_1  0.5000000000000004
    rx_2_1    los_dt_1_2_2_1_8_1  0.46875000000000044
    rx_2_1    los_1_2_2_1_10_1  -0.5000000000000001
    rx_2_1    los_dt_1_2_2_1_10_1  -0.4687500000000001
    rx_2_1    los_1_2_2_1_11_1  -0.8660254037844384
    rx_2_1    los_dt_1_2_2_1_11_1  -0.811898816047911
    rx_2_1    los_1_2_2_1_12_1  0.1549677688452121
    rx_2_1    los_dt_1_2_2_1_12_1  0.14528228329238635
    rx_2_1    los_1_2_2_1_13_1  -0.9783497031189411
    rx_2_1    los_dt_1_2_2_1_13_1  -0.9172028466740073
    rx_2_1    los_1_2_2_1_14_1  -0.25163385176495134
    rx_2_1    los_dt_1_2_2_1_14_1  -0.23590673602964188
    rx_2_1    los_1_2_2_1_15_1  0.978549784986749
    rx_2_1    los_dt_1_2_2_1_15_1  0.9173904234250773
    rx_2_1    seg_2_0_0_3_1  1
    rx_2_1    seg_2_0_1_1_0  -1
    rx_2_1    seg_2_0_1_3_0  1
    rx_2_1    seg_2_1_0_1_1  -1
    rx_2_1    seg_2_1_1_1_0  -1
    rx_2_1    seg_2_1_1_3_0  1
    rx_2_1    seg_2_2_0_0_1  0.1549677688452121
    rx_2_1    seg_2_2_0_2_1  -0.9783497031189413
    rx_2_1    seg_2_2_0_3_1  -1
    rx_2_1    seg_2_2_1_0_0  0.1549677688452121
    rx_2_1    seg_2_2_1_2_0  -0.9783497031189413
    rx_2_1    seg_2_2_1_3_0  -1
    rx_2_1    seg_2_2_1_4_0  -0.25163385176495134
    rx_2_1    sweep_0_2_0_xp_2  1
    rx_2_1    sweep_1_2_0_xp_2  1
    rx_2_1    sweep_0_2_1_xp_0  1
    rx_2_1    sweep_0_2_1_xp_1  1
    rx_2_1    sweep_0_2_1_xn_0  -1
    rx_2_1    sweep_0_2_1_xn_1  -1
    rx_2_1    sweep_1_2_1_xp_0  1
    rx_2_1    sweep_1_2_1_xp_1  1
    rx_2_1    sweep_1_2_1_xn_0  -1
    rx_2_1    sweep_1_2_1_xn_1  -1
    rx_2_1    target_0_1_1  1
    rx_2_1    target_0_1_3  -1
    ry_2_1    dy_def_2_0  -1
    ry_2_1    dy_def_2_1  1
    ry_2_1    cone_0_2_1_0_0  -0.8660254037844387
    ry_2_1    cone_0_2_1_0_1  -0.38268343236508895
    ry_2_1    cone_0_2_1_0_5  0.8660254037844387
    ry_2_1    cone_0_2_1_1_0  -1
    ry_2_1    cone_0_2_1_1_5  0.5000000000000001
    ry_2_1    cone_0_2_1_2_0  -0.8660254037844387
    ry_2_1    cone_0_2_1_3_0  -0.4999999999999998
    ry_2_1    cone_0_2_1_3_5  -0.5000000000000003
    ry_2_1    cone_0_2_1_4_5  -0.8660254037844385
    ry_2_1    cone_0_2_1_5_0  0.5000000000000004
    ry_2_1    cone_0_2_1_5_3  0.38268343236509106
    ry_2_1    cone_0_2_1_5_4  0.1305261922200492
    ry_2_1    cone_0_2_1_5_5  -1
    ry_2_1    cone_0_2_1_6_0  0.8660254037844387
    ry_2_1    cone_0_2_1_6_1  0.3826834323650905
    ry_2_1    cone_0_2_1_6_2  0.1305261922200499
    ry_2_1    cone_0_2_1_6_3  -0.13052619222005132
    ry_2_1    cone_0_2_1_6_4  -0.3826834323650906
    ry_2_1    cone_0_2_1_6_5  -0.8660254037844386
    ry_2_1    cone_0_2_1_7_0  1
    ry_2_1    cone_0_2_1_7_1  -0.1305261922200525
    ry_2_1    cone_0_2_1_7_2  -0.3826834323650897
    ry_2_1    cone_0_2_1_7_3  -0.6087614290087194
    ry_2_1    cone_0_2_1_7_4  -0.7933533402912364
    ry_2_1    cone_0_2_1_7_5  -0.5000000000000006
    ry_2_1    cone_0_2_1_8_0  0.8660254037844387
    ry_2_1    cone_0_2_1_8_1  -0.6087614290087197
    ry_2_1    cone_0_2_1_8_2  -0.7933533402912362
    ry_2_1    cone_0_2_1_8_3  -0.9238795325112862
    ry_2_1    cone_0_2_1_8_4  -0.9914448613738106
    ry_2_1    cone_0_2_1_9_0  0.5000000000000006
    ry_2_1    cone_0_2_1_9_1  -0.9238795325112862
    ry_2_1    cone_0_2_1_9_2  -0.9914448613738105
    ry_2_1    cone_0_2_1_9_3  -0.9914448613738105
    ry_2_1    cone_0_2_1_9_4  -0.9238795325112876
    ry_2_1    cone_0_2_1_9_5  0.4999999999999994
    ry_2_1    cone_0_2_1_10_1  -0.9914448613738106
    ry_2_1    cone_0_2_1_10_2  -0.9238795325112864
    ry_2_1    cone_0_2_1_10_3  -0.7933533402912362
    ry_2_1    cone_0_2_1_10_4  -0.6087614290087204
    ry_2_1    cone_0_2_1_10_5  0.8660254037844384
    ry_2_1    cone_0_2_1_11_0  -0.4999999999999994
    ry_2_1    cone_0_2_1_11_1  -0.7933533402912344
    ry_2_1    cone_0_2_1_11_2  -0.6087614290087223
    ry_2_1    cone_0_2_1_11_3  -0.38268343236509084
    ry_2_1    cone_0_2_1_11_5  1
    ry_2_1    cone_1_2_1_0_0  -0.8660254037844387
    ry_2_1    cone_1_2_1_0_1  -0.38268343236508895
    ry_2_1    cone_1_2_1_0_2  -0.13052619222005205
    ry_2_1    cone_1_2_1_0_3  0.13052619222005113
    ry_2_1    cone_1_2_1_0_4  0.382683432365091
    ry_2_1    cone_1_2_1_0_5  0.8660254037844387
    ry_2_1    cone_1_2_1_1_0  -1
    ry_2_1    cone_1_2_1_1_1  0.13052619222005232
    ry_2_1    cone_1_2_1_1_2  0.38268343236508967
    ry_2_1    cone_1_2_1_1_3  0.6087614290087202
    ry_2_1    cone_1_2_1_1_4  0.7933533402912356
    ry_2_1    cone_1_2_1_1_5  0.5000000000000001
    ry_2_1    cone_1_2_1_2_0  -0.8660254037844387
    ry_2_1    cone_1_2_1_2_1  0.6087614290087201
    ry_2_1    cone_1_2_1_2_2  0.7933533402912354
    ry_2_1    cone_1_2_1_2_3  0.9238795325112866
    ry_2_1    cone_1_2_1_2_4  0.9914448613738106
    ry_2_1    cone_1_2_1_3_0  -0.4999999999999998
    ry_2_1    cone_1_2_1_3_1  0.9238795325112867
    ry_2_1    cone_1_2_1_3_2  0.9914448613738105
    ry_2_1    cone_1_2_1_3_3  0.9914448613738105
    ry_2_1    cone_1_2_1_3_4  0.9238795325112867
    ry_2_1    cone_1_2_1_3_5  -0.5000000000000003
    ry_2_1    cone_1_2_1_4_1  0.9914448613738104
    ry_2_1    cone_1_2_1_4_2  0.9238795325112867
    ry_2_1    cone_1_2_1_4_3  0.793353340291235
    ry_2_1    cone_1_2_1_4_4  0.6087614290087209
    ry_2_1    cone_1_2_1_4_5  -0.8660254037844385
    ry_2_1    cone_1_2_1_5_0  0.5000000000000004
    ry_2_1    cone_1_2_1_5_1  0.7933533402912348
    ry_2_1    cone_1_2_1_5_2  0.6087614290087203
    ry_2_1    cone_1_2_1_5_3  0.38268343236509106
    ry_2_1    cone_1_2_1_5_4  0.1305261922200492
    ry_2_1    cone_1_2_1_5_5  -1
    ry_2_1    cone_1_2_1_6_0  0.8660254037844387
    ry_2_1    cone_1_2_1_6_1  0.3826834323650905
    ry_2_1    cone_1_2_1_6_2  0.1305261922200499
    ry_2_1    cone_1_2_1_6_3  -0.13052619222005132
    ry_2_1    cone_1_2_1_6_4  -0.3826834323650906
    ry_2_1    cone_1_2_1_6_5  -0.8660254037844386
    ry_2_1    cone_1_2_1_7_0  1
    ry_2_1    cone_1_2_1_7_1  -0.1305261922200525
    ry_2_1    cone_1_2_1_7_2  -0.3826834323650897
    ry_2_1    cone_1_2_1_7_3  -0.6087614290087194
    ry_2_1    cone_1_2_1_7_4  -0.7933533402912364
    ry_2_1    cone_1_2_1_7_5  -0.5000000000000006
    ry_2_1    cone_1_2_1_8_0  0.8660254037844387
    ry_2_1    cone_1_2_1_8_1  -0.6087614290087197
    ry_2_1    cone_1_2_1_8_2  -0.7933533402912362
    ry_2_1    cone_1_2_1_8_3  -0.9238795325112862
    ry_2_1    cone_1_2_1_8_4  -0.9914448613738106
    ry_2_1    cone_1_2_1_9_0  0.5000000000000006
    ry_2_1    cone_1_2_1_9_1  -0.9238795325112862
    ry_2_1    cone_1_2_1_9_2  -0.9914448613738105
    ry_2_1    cone_1_2_1_9_3  -0.9914448613738105
    ry_2_1    cone_1_2_1_9_4  -0.9238795325112876
    ry_2_1    cone_1_2_1_9_5  0.4999999999999994
    ry_2_1    cone_1_2_1_10_1  -0.9914448613738106
    ry_2_1    cone_1_2_1_10_2  -0.9238795325112864
    ry_2_1    cone_1_2_1_10_3  -0.7933533402912362
    ry_2_1    cone_1_2_1_10_4  -0.6087614290087204
    ry_2_1    cone_1_2_1_10_5  0.8660254037844384
    ry_2_1    cone_1_2_1_11_0  -0.4999999999999994
    ry_2_1    cone_1_2_1_11_1  -0.7933533402912344
    ry_2_1    cone_1_2_1_11_2  -0.6087614290087223
    ry_2_1    cone_1_2_1_11_3  -0.38268343236509084
    ry_2_1    cone_1_2_1_11_4  -0.13052619222005102
    ry_2_1    cone_1_2_1_11_5  1
    ry_2_1    cone_dt_1_2_0_6_5  -0.05412658773652741
    ry_2_1    cone_dt_1_2_1_0_0  -0.8118988160479113
    ry_2_1    cone_dt_1_2_1_0_1  -0.3587657178422717
    ry_2_1    cone_dt_1_2_1_0_2  -0.12236830520629811
    ry_2_1    cone_dt_1_2_1_0_3  0.12236830520629811
    ry_2_1    cone_dt_1_2_1_0_4  0.35876571784227174
    ry_2_1    cone_dt_1_2_1_0_5  0.8118988160479113
    ry_2_1    cone_dt_1_2_1_1_0  -0.9375
    ry_2_1    cone_dt_1_2_1_1_1  0.12236830520629811
    ry_2_1    cone_dt_1_2_1_1_2  0.3587657178422717
    ry_2_1    cone_dt_1_2_1_1_3  0.5707138396956757
    ry_2_1    cone_dt_1_2_1_1_4  0.743768756523033
    ry_2_1    cone_dt_1_2_1_1_5  0.4687500000000001
    ry_2_1    cone_dt_1_2_1_2_0  -0.8118988160479113
    ry_2_1    cone_dt_1_2_1_2_1  0.5707138396956757
    ry_2_1    cone_dt_1_2_1_2_2  0.743768756523033
    ry_2_1    cone_dt_1_2_1_2_3  0.8661370617293314
    ry_2_1    cone_dt_1_2_1_2_4  0.9294795575379472
    ry_2_1    cone_dt_1_2_1_3_0  -0.46874999999999994
    ry_2_1    cone_dt_1_2_1_3_1  0.8661370617293315
    ry_2_1    cone_dt_1_2_1_3_2  0.9294795575379472
    ry_2_1    cone_dt_1_2_1_3_3  0.9294795575379472
    ry_2_1    cone_dt_1_2_1_3_4  0.866137061729331
    ry_2_1    cone_dt_1_2_1_3_5  -0.4687500000000002
    ry_2_1    cone_dt_1_2_1_4_1  0.9294795575379472
    ry_2_1    cone_dt_1_2_1_4_2  0.8661370617293314
    ry_2_1    cone_dt_1_2_1_4_3  0.7437687565230331
    ry_2_1    cone_dt_1_2_1_4_4  0.5707138396956756
    ry_2_1    cone_dt_1_2_1_4_5  -0.811898816047911
    ry_2_1    cone_dt_1_2_1_5_0  0.4687500000000002
    ry_2_1    cone_dt_1_2_1_5_1  0.7437687565230328
    ry_2_1    cone_dt_1_2_1_5_2  0.5707138396956756
    ry_2_1    cone_dt_1_2_1_5_3  0.3587657178422714
    ry_2_1    cone_dt_1_2_1_5_4  0.1223683052062983
    ry_2_1    cone_dt_1_2_1_5_5  -0.9375
    ry_2_1    cone_dt_1_2_1_6_0  0.8118988160479113
    ry_2_1    cone_dt_1_2_1_6_1  0.3587657178422714
    ry_2_1    cone_dt_1_2_1_6_2  0.1223683052062983
    ry_2_1    cone_dt_1_2_1_6_3  -0.12236830520629804
    ry_2_1    cone_dt_1_2_1_6_4  -0.358765717842272
    ry_2_1    cone_dt_1_2_1_6_5  -0.8118988160479111
    ry_2_1    cone_dt_1_2_1_7_0  0.9375
    ry_2_1    cone_dt_1_2_1_7_1  -0.12236830520629804
    ry_2_1    cone_dt_1_2_1_7_2  -0.3587657178422719
    ry_2_1    cone_dt_1_2_1_7_3  -0.5707138396956752
    ry_2_1    cone_dt_1_2_1_7_4  -0.7437687565230328
    ry_2_1    cone_dt_1_2_1_7_5  -0.46875000000000044
    ry_2_1    cone_dt_1_2_1_8_0  0.8118988160479113
    ry_2_1    cone_dt_1_2_1_8_1  -0.5707138396956752
    ry_2_1    cone_dt_1_2_1_8_2  -0.7437687565230328
    ry_2_1    cone_dt_1_2_1_8_3  -0.8661370617293314
    ry_2_1    cone_dt_1_2_1_8_4  -0.9294795575379474
    ry_2_1    cone_dt_1_2_1_9_0  0.46875000000000044
    ry_2_1    cone_dt_1_2_1_9_1  -0.8661370617293312
    ry_2_1    cone_dt_1_2_1_9_2  -0.9294795575379471
    ry_2_1    cone_dt_1_2_1_9_3  -0.9294795575379472
    ry_2_1    cone_dt_1_2_1_9_4  -0.8661370617293316
    ry_2_1    cone_dt_1_2_1_9_5  0.46874999999999944
    ry_2_1    cone_dt_1_2_1_10_1  -0.9294795575379472
    ry_2_1    cone_dt_1_2_1_10_2  -0.8661370617293315
    ry_2_1    cone_dt_1_2_1_10_3  -0.7437687565230331
    ry_2_1    cone_dt_1_2_1_10_4  -0.570713839695676
    ry_2_1    cone_dt_1_2_1_10_5  0.811898816047911
    ry_2_1    cone_dt_1_2_1_11_0  -0.46874999999999944
    ry_2_1    cone_dt_1_2_1_11_1  -0.7437687565230335
    ry_2_1    cone_dt_1_2_1_11_2  -0.5707138396956761
    ry_2_1    cone_dt_1_2_1_11_3  -0.35876571784227207
    ry_2_1    cone_dt_1_2_1_11_4  -0.12236830520629939
    ry_2_1    cone_dt_1_2_1_11_5  0.9375
    ry_2_1    los_0_2_0_1_7_1  0.4999999999999997
    ry_2_1    los_dt_0_2_0_1_7_1  0.4687499999999997
    ry_2_1    los_0_2_0_1_8_1  0.8660254037844384
    ry_2_1    los_dt_0_2_0_1_8_1  0.811898816047911
    ry_2_1    los_1_2_0_1_1_1  -0.49999999999999994
    ry_2_1    los_dt_1_2_0_1_1_1  -0.46874999999999994
    ry_2_1    los_1_2_0_1_2_1  -0.8660254037844386
    ry_2_1    los_dt_1_2_0_1_2_1  -0.8118988160479111
    ry_2_1    los_1_2_0_1_4_1  -0.8660254037844387
    ry_2_1    los_dt_1_2_0_1_4_1  -0.8118988160479113
    ry_2_1    los_1_2_0_1_5_1  -0.49999999999999994
    ry_2_1    los_dt_1_2_0_1_5_1  -0.46874999999999994
    ry_2_1    los_1_2_0_1_7_1  0.4999999999999997
    ry_2_1    los_dt_1_2_0_1_7_1  0.4687499999999997
    ry_2_1    los_1_2_0_1_8_1  0.8660254037844384
    ry_2_1    los_dt_1_2_0_1_8_1  0.811898816047911
    ry_2_1    los_1_2_0_1_9_1  1
    ry_2_1    los_dt_1_2_0_1_9_1  0.9375
    ry_2_1    los_1_2_0_1_10_1  0.8660254037844386
    ry_2_1    los_dt_1_2_0_1_10_1  0.8118988160479111
    ry_2_1    los_1_2_0_1_11_1  0.5000000000000004
    ry_2_1    los_dt_1_2_0_1_11_1  0.46875000000000044
    ry_2_1    los_0_2_1_1_1_1  -0.49999999999999994
    ry_2_1    los_dt_0_2_1_1_1_1  -0.46874999999999994
    ry_2_1    los_0_2_1_1_2_1  -0.8660254037844386
    ry_2_1    los_dt_0_2_1_1_2_1  -0.8118988160479111
    ry_2_1    los_0_2_1_1_3_1  -1
    ry_2_1    los_dt_0_2_1_1_3_1  -0.9375
    ry_2_1    los_0_2_1_1_4_1  -0.8660254037844387
    ry_2_1    los_dt_0_2_1_1_4_1  -0.8118988160479113
    ry_2_1    los_0_2_1_1_11_1  0.5000000000000004
    ry_2_1    los_dt_0_2_1_1_11_1  0.46875000000000044
    ry_2_1    los_1_2_1_1_1_1  -0.49999999999999994
    ry_2_1    los_dt_1_2_1_1_1_1  -0.46874999999999994
    ry_2_1    los_1_2_1_1_2_1  -0.8660254037844386
    ry_2_1    los_dt_1_2_1_1_2_1  -0.8118988160479111
    ry_2_1    los_1_2_1_1_3_1  -1
    ry_2_1    los_dt_1_2_1_1_3_1  -0.9375
    ry_2_1    los_1_2_1_1_4_1  -0.8660254037844387
    ry_2_1    los_dt_1_2_1_1_4_1  -0.8118988160479113
    ry_2_1    los_1_2_1_1_5_1  -0.49999999999999994
    ry_2_1    los_dt_1_2_1_1_5_1  -0.46874999999999994
    ry_2_1    los_1_2_1_1_7_1  0.4999999999999997
    ry_2_1    los_dt_1_2_1_1_7_1  0.4687499999999997
    ry_2_1    los_1_2_1_1_8_1  0.8660254037844384
    ry_2_1    los_dt_1_2_1_1_8_1  0.811898816047911
    ry_2_1    los_1_2_1_1_9_1  1
    ry_2_1    los_dt_1_2_1_1_9_1  0.9375
    ry_2_1    los_1_2_1_1_10_1  0.8660254037844386
    ry_2_1    los_dt_1_2_1_1_10_1  0.8118988160479111
    ry_2_1    los_1_2_1_1_11_1  0.5000000000000004
    ry_2_1    los_dt_1_2_1_1_11_1  0.46875000000000044
    ry_2_1    los_0_2_2_1_1_1  -0.49999999999999994
    ry_2_1    los_dt_0_2_2_1_1_1  -0.46874999999999994
    ry_2_1    los_0_2_2_1_2_1  -0.8660254037844386
    ry_2_1    los_dt_0_2_2_1_2_1  -0.8118988160479111
    ry_2_1    los_0_2_2_1_9_1  1
    ry_2_1    los_dt_0_2_2_1_9_1  0.9375
    ry_2_1    los_0_2_2_1_10_1  0.8660254037844386
    ry_2_1    los_dt_0_2_2_1_10_1  0.8118988160479111
    ry_2_1    los_0_2_2_1_11_1  0.5000000000000004
    ry_2_1    los_dt_0_2_2_1_11_1  0.46875000000000044
    ry_2_1    los_0_2_2_1_13_1  0.20695859104439135
    ry_2_1    los_dt_0_2_2_1_13_1  0.1940236791041169
    ry_2_1    los_1_2_2_1_1_1  -0.49999999999999994
    ry_2_1    los_dt_1_2_2_1_1_1  -0.46874999999999994
    ry_2_1    los_1_2_2_1_2_1  -0.8660254037844386
    ry_2_1    los_dt_1_2_2_1_2_1  -0.8118988160479111
    ry_2_1    los_1_2_2_1_5_1  -0.49999999999999994
    ry_2_1    los_dt_1_2_2_1_5_1  -0.46874999999999994
    ry_2_1    los_1_2_2_1_7_1  0.4999999999999997
    ry_2_1    los_dt_1_2_2_1_7_1  0.4687499999999997
    ry_2_1    los_1_2_2_1_8_1  0.8660254037844384
    ry_2_1    los_dt_1_2_2_1_8_1  0.811898816047911
    ry_2_1    los_1_2_2_1_9_1  1
    ry_2_1    los_dt_1_2_2_1_9_1  0.9375
    ry_2_1    los_1_2_2_1_10_1  0.8660254037844386
    ry_2_1    los_dt_1_2_2_1_10_1  0.8118988160479111
    ry_2_1    los_1_2_2_1_11_1  0.5000000000000004
    ry_2_1    los_dt_1_2_2_1_11_1  0.46875000000000044
    ry_2_1    los_1_2_2_1_12_1  0.9879195263882262
    ry_2_1    los_dt_1_2_2_1_12_1  0.926174555988962
    ry_2_1    los_1_2_2_1_13_1  0.20695859104439135
    ry_2_1    los_dt_1_2_2_1_13_1  0.1940236791041169
    ry_2_1    los_1_2_2_1_14_1  -0.9678225067882719
    ry_2_1    los_dt_1_2_2_1_14_1  -0.9073336001140049
    ry_2_1    los_1_2_2_1_15_1  -0.2060104810498418
    ry_2_1    los_dt_1_2_2_1_15_1  -0.19313482598422668
    ry_2_1    seg_2_0_0_0_1  1
    ry_2_1    seg_2_0_1_0_0  1
    ry_2_1    seg_2_1_0_2_1  -1
    ry_2_1    seg_2_1_1_0_0  1
    ry_2_1    seg_2_1_1_2_0  -1
    ry_2_1    seg_2_2_0_0_1  0.9879195263882262
    ry_2_1    seg_2_2_0_1_1  1
    ry_2_1    seg_2_2_0_2_1  0.20695859104439118
    ry_2_1    seg_2_2_1_0_0  0.9879195263882262
    ry_2_1    seg_2_2_1_1_0  1
    ry_2_1    seg_2_2_1_2_0  0.20695859104439118
    ry_2_1    seg_2_2_1_4_0  -0.9678225067882719
    ry_2_1    sweep_0_2_0_yp_2  1
    ry_2_1    sweep_0_2_1_yp_0  1
    ry_2_1    sweep_0_2_1_yp_1  1
    ry_2_1    sweep_0_2_1_yn_0  -1
    ry_2_1    sweep_0_2_1_yn_1  -1
    ry_2_1    sweep_1_2_1_yp_0  1
    ry_2_1    sweep_1_2_1_yp_1  1
    ry_2_1    sweep_1_2_1_yn_0  -1
    ry_2_1    sweep_1_2_1_yn_1  -1
    ry_2_1    target_0_1_0  -1
    ry_2_1    target_0_1_2  1
    xi_2_1    speed_update_2_0  1
    xi_2_1    sigma_def_2_1  -4
    xi_2_1    speed_update_2_1  -1
    xi_2_1    lead_x_up_2_1_0  -2
    xi_2_1    lead_x_lo_2_1_0  2
    xi_2_1    lead_x_up_2_1_1  -1.7320508075688774
    xi_2_1    lead_x_lo_2_1_1  1.7320508075688774
    xi_2_1    lead_y_up_2_1_1  -0.9999999999999999
    xi_2_1    lead_y_lo_2_1_1  0.9999999999999999
    xi_2_1    lead_x_up_2_1_2  -1.0000000000000002
    xi_2_1    lead_x_lo_2_1_2  1.0000000000000002
    xi_2_1    lead_y_up_2_1_2  -1.7320508075688772
    xi_2_1    lead_y_lo_2_1_2  1.7320508075688772
    xi_2_1    lead_y_up_2_1_3  -2
    xi_2_1    lead_y_lo_2_1_3  2
    xi_2_1    lead_x_up_2_1_4  0.9999999999999996
    xi_2_1    lead_x_lo_2_1_4  -0.9999999999999996
    xi_2_1    lead_y_up_2_1_4  -1.7320508075688774
    xi_2_1    lead_y_lo_2_1_4  1.7320508075688774
    xi_2_1    lead_x_up_2_1_5  1.7320508075688774
    xi_2_1    lead_x_lo_2_1_5  -1.7320508075688774
    xi_2_1    lead_y_up_2_1_5  -0.9999999999999999
    xi_2_1    lead_y_lo_2_1_5  0.9999999999999999
    xi_2_1    lead_x_up_2_1_6  2
    xi_2_1    lead_x_lo_2_1_6  -2
    xi_2_1    lead_x_up_2_1_7  1.7320508075688776
    xi_2_1    lead_x_lo_2_1_7  -1.7320508075688776
    xi_2_1    lead_y_up_2_1_7  0.9999999999999994
    xi_2_1    lead_y_lo_2_1_7  -0.9999999999999994
    xi_2_1    lead_x_up_2_1_8  1.0000000000000009
    xi_2_1    lead_x_lo_2_1_8  -1.0000000000000009
    xi_2_1    lead_y_up_2_1_8  1.7320508075688767
    xi_2_1    lead_y_lo_2_1_8  -1.7320508075688767
    xi_2_1    lead_y_up_2_1_9  2
    xi_2_1    lead_y_lo_2_1_9  -2
    xi_2_1    lead_x_up_2_1_10  -1.0000000000000002
    xi_2_1    lead_x_lo_2_1_10  1.0000000000000002
    xi_2_1    lead_y_up_2_1_10  1.7320508075688772
    xi_2_1    lead_y_lo_2_1_10  -1.7320508075688772
    xi_2_1    lead_x_up_2_1_11  -1.7320508075688767
    xi_2_1    lead_x_lo_2_1_11  1.7320508075688767
    xi_2_1    lead_y_up_2_1_11  1.0000000000000009
    xi_2_1    lead_y_lo_2_1_11  -1.0000000000000009
    rx_2_2    dx_def_2_1  -1
    rx_2_2    dx_def_2_2  1
    rx_2_2    cone_0_2_2_0_0  -0.4999999999999998
    rx_2_2    cone_0_2_2_0_1  0.9238795325112872
    rx_2_2    cone_0_2_2_0_5  -0.4999999999999998
    rx_2_2    cone_0_2_2_1_5  -0.8660254037844385
    rx_2_2    cone_0_2_2_2_0  0.4999999999999999
    rx_2_2    cone_0_2_2_2_5  -1
    rx_2_2    cone_0_2_2_3_0  0.8660254037844387
    rx_2_2    cone_0_2_2_3_5  -0.8660254037844385
    rx_2_2    cone_0_2_2_4_0  1
    rx_2_2    cone_0_2_2_4_5  -0.5000000000000003
    rx_2_2    cone_0_2_2_5_0  0.8660254037844384
    rx_2_2    cone_0_2_2_5_3  -0.9238795325112863
    rx_2_2    cone_0_2_2_5_4  -0.9914448613738107
    rx_2_2    cone_0_2_2_6_0  0.4999999999999998
    rx_2_2    cone_0_2_2_6_1  -0.9238795325112864
    rx_2_2    cone_0_2_2_6_2  -0.9914448613738106
    rx_2_2    cone_0_2_2_6_3  -0.9914448613738105
    rx_2_2    cone_0_2_2_6_4  -0.9238795325112864
    rx_2_2    cone_0_2_2_6_5  0.5000000000000002
    rx_2_2    cone_0_2_2_7_1  -0.9914448613738103
    rx_2_2    cone_0_2_2_7_2  -0.9238795325112867
    rx_2_2    cone_0_2_2_7_3  -0.793353340291236
    rx_2_2    cone_0_2_2_7_4  -0.6087614290087191
    rx_2_2    cone_0_2_2_7_5  0.8660254037844384
    rx_2_2    cone_0_2_2_8_0  -0.4999999999999998
    rx_2_2    cone_0_2_2_8_1  -0.793353340291236
    rx_2_2    cone_0_2_2_8_2  -0.6087614290087194
    rx_2_2    cone_0_2_2_8_3  -0.3826834323650912
    rx_2_2    cone_0_2_2_8_4  -0.13052619222005
    rx_2_2    cone_0_2_2_8_5  1
    rx_2_2    cone_0_2_2_9_0  -0.8660254037844384
    rx_2_2    cone_0_2_2_9_1  -0.3826834323650911
    rx_2_2    cone_0_2_2_9_2  -0.13052619222005146
    rx_2_2    cone_0_2_2_9_3  0.13052619222005224
    rx_2_2    cone_0_2_2_9_4  0.38268343236508773
    rx_2_2    cone_0_2_2_9_5  0.8660254037844389
    rx_2_2    cone_0_2_2_10_0  -1
    rx_2_2    cone_0_2_2_10_1  0.13052619222005038
    rx_2_2    cone_0_2_2_10_2  0.3826834323650908
    rx_2_2    cone_0_2_2_10_3  0.6087614290087194
    rx_2_2    cone_0_2_2_10_4  0.7933533402912352
    rx_2_2    cone_0_2_2_10_5  0.5000000000000006
    rx_2_2    cone_0_2_2_11_0  -0.8660254037844389
    rx_2_2    cone_0_2_2_11_1  0.6087614290087217
    rx_2_2    cone_0_2_2_11_2  0.7933533402912338
    rx_2_2    cone_0_2_2_11_3  0.9238795325112863
    rx_2_2    cone_1_2_2_0_0  -0.4999999999999998
    rx_2_2    cone_1_2_2_0_1  0.9238795325112872
    rx_2_2    cone_1_2_2_0_2  0.9914448613738103
    rx_2_2    cone_1_2_2_0_3  0.9914448613738105
    rx_2_2    cone_1_2_2_0_4  0.9238795325112862
    rx_2_2    cone_1_2_2_0_5  -0.4999999999999998
    rx_2_2    cone_1_2_2_1_1  0.9914448613738104
    rx_2_2    cone_1_2_2_1_2  0.9238795325112868
    rx_2_2    cone_1_2_2_1_3  0.7933533402912355
    rx_2_2    cone_1_2_2_1_4  0.60876142900872
    rx_2_2    cone_1_2_2_1_5  -0.8660254037844385
    rx_2_2    cone_1_2_2_2_0  0.4999999999999999
    rx_2_2    cone_1_2_2_2_1  0.7933533402912355
    rx_2_2    cone_1_2_2_2_2  0.6087614290087204
    rx_2_2    cone_1_2_2_2_3  0.38268343236509
    rx_2_2    cone_1_2_2_2_4  0.13052619222005055
    rx_2_2    cone_1_2_2_2_5  -1
    rx_2_2    cone_1_2_2_3_0  0.8660254037844387
    rx_2_2    cone_1_2_2_3_1  0.3826834323650899
    rx_2_2    cone_1_2_2_3_2  0.13052619222005074
    rx_2_2    cone_1_2_2_3_3  -0.1305261922200512
    rx_2_2    cone_1_2_2_3_4  -0.3826834323650898
    rx_2_2    cone_1_2_2_3_5  -0.8660254037844385
    rx_2_2    cone_1_2_2_4_0  1
    rx_2_2    cone_1_2_2_4_1  -0.13052619222005235
    rx_2_2    cone_1_2_2_4_2  -0.3826834323650897
    rx_2_2    cone_1_2_2_4_3  -0.6087614290087208
    rx_2_2    cone_1_2_2_4_4  -0.793353340291235
    rx_2_2    cone_1_2_2_4_5  -0.5000000000000003
    rx_2_2    cone_1_2_2_5_0  0.8660254037844384
    rx_2_2    cone_1_2_2_5_1  -0.6087614290087211
    rx_2_2    cone_1_2_2_5_2  -0.7933533402912353
    rx_2_2    cone_1_2_2_5_3  -0.9238795325112863
    rx_2_2    cone_1_2_2_5_4  -0.9914448613738107
    rx_2_2    cone_1_2_2_6_0  0.4999999999999998
    rx_2_2    cone_1_2_2_6_1  -0.9238795325112864
    rx_2_2    cone_1_2_2_6_2  -0.9914448613738106
    rx_2_2    cone_1_2_2_6_3  -0.9914448613738105
    rx_2_2    cone_1_2_2_6_4  -0.9238795325112864
    rx_2_2    cone_1_2_2_6_5  0.5000000000000002
    rx_2_2    cone_1_2_2_7_1  -0.9914448613738103
    rx_2_2    cone_1_2_2_7_2  -0.9238795325112867
    rx_2_2    cone_1_2_2_7_3  -0.793353340291236
    rx_2_2    cone_1_2_2_7_4  -0.6087614290087191
    rx_2_2    cone_1_2_2_7_5  0.8660254037844384
    rx_2_2    cone_1_2_2_8_0  -0.4999999999999998
    rx_2_2    cone_1_2_2_8_1  -0.793353340291236
    rx_2_2    cone_1_2_2_8_2  -0.6087614290087194
    rx_2_2    cone_1_2_2_8_3  -0.3826834323650912
    rx_2_2    cone_1_2_2_8_4  -0.13052619222005
    rx_2_2    cone_1_2_2_8_5  1
    rx_2_2    cone_1_2_2_9_0  -0.8660254037844384
    rx_2_2    cone_1_2_2_9_1  -0.3826834323650911
    rx_2_2    cone_1_2_2_9_2  -0.13052619222005146
    rx_2_2    cone_1_2_2_9_3  0.13052619222005224
    rx_2_2    cone_1_2_2_9_4  0.38268343236508773
    rx_2_2    cone_1_2_2_9_5  0.8660254037844389
    rx_2_2    cone_1_2_2_10_0  -1
    rx_2_2    cone_1_2_2_10_1  0.13052619222005038
    rx_2_2    cone_1_2_2_10_2  0.3826834323650908
    rx_2_2    cone_1_2_2_10_3  0.6087614290087194
    rx_2_2    cone_1_2_2_10_4  0.7933533402912352
    rx_2_2    cone_1_2_2_10_5  0.5000000000000006
    rx_2_2    cone_1_2_2_11_0  -0.8660254037844389
    rx_2_2    cone_1_2_2_11_1  0.6087614290087217
    rx_2_2    cone_1_2_2_11_2  0.7933533402912338
    rx_2_2    cone_1_2_2_11_3  0.9238795325112863
    rx_2_2    cone_1_2_2_11_4  0.9914448613738105
    rx_2_2    cone_dt_1_2_1_0_0  -0.031249999999999997
    rx_2_2    cone_dt_1_2_1_0_1  0.05774247078195543
    rx_2_2    cone_dt_1_2_1_0_2  0.06196530383586315
    rx_2_2    cone_dt_1_2_1_0_3  0.06196530383586316
    rx_2_2    cone_dt_1_2_1_0_4  0.05774247078195542
    rx_2_2    cone_dt_1_2_1_0_5  -0.031249999999999997
    rx_2_2    cone_dt_1_2_1_1_1  0.06196530383586315
    rx_2_2    cone_dt_1_2_1_1_2  0.05774247078195543
    rx_2_2    cone_dt_1_2_1_1_3  0.0495845837682022
    rx_2_2    cone_dt_1_2_1_1_4  0.03804758931304505
    rx_2_2    cone_dt_1_2_1_1_5  -0.05412658773652741
    rx_2_2    cone_dt_1_2_1_2_0  0.031249999999999997
    rx_2_2    cone_dt_1_2_1_2_1  0.0495845837682022
    rx_2_2    cone_dt_1_2_1_2_2  0.03804758931304505
    rx_2_2    cone_dt_1_2_1_2_3  0.023917714522818115
    rx_2_2    cone_dt_1_2_1_2_4  0.008157887013753242
    rx_2_2    cone_dt_1_2_1_2_5  -0.0625
    rx_2_2    cone_dt_1_2_1_3_0  0.05412658773652742
    rx_2_2    cone_dt_1_2_1_3_1  0.02391771452281811
    rx_2_2    cone_dt_1_2_1_3_2  0.008157887013753211
    rx_2_2    cone_dt_1_2_1_3_3  -0.008157887013753203
    rx_2_2    cone_dt_1_2_1_3_4  -0.023917714522818156
    rx_2_2    cone_dt_1_2_1_3_5  -0.0541265877365274
    rx_2_2    cone_dt_1_2_1_4_0  0.0625
    rx_2_2    cone_dt_1_2_1_4_1  -0.00815788701375321
    rx_2_2    cone_dt_1_2_1_4_2  -0.023917714522818115
    rx_2_2    cone_dt_1_2_1_4_3  -0.03804758931304503
    rx_2_2    cone_dt_1_2_1_4_4  -0.04958458376820219
    rx_2_2    cone_dt_1_2_1_4_5  -0.03125000000000002
    rx_2_2    cone_dt_1_2_1_5_0  0.0541265877365274
    rx_2_2    cone_dt_1_2_1_5_1  -0.038047589313045055
    rx_2_2    cone_dt_1_2_1_5_2  -0.04958458376820219
    rx_2_2    cone_dt_1_2_1_5_3  -0.05774247078195543
    rx_2_2    cone_dt_1_2_1_5_4  -0.06196530383586316
    rx_2_2    cone_dt_1_2_1_6_0  0.031249999999999997
    rx_2_2    cone_dt_1_2_1_6_1  -0.05774247078195543
    rx_2_2    cone_dt_1_2_1_6_2  -0.06196530383586316
    rx_2_2    cone_dt_1_2_1_6_3  -0.06196530383586315
    rx_2_2    cone_dt_1_2_1_6_4  -0.05774247078195542
    rx_2_2    cone_dt_1_2_1_6_5  0.03125000000000001
    rx_2_2    cone_dt_1_2_1_7_1  -0.06196530383586315
    rx_2_2    cone_dt_1_2_1_7_2  -0.057742470781955414
    rx_2_2    cone_dt_1_2_1_7_3  -0.049584583768202226
    rx_2_2    cone_dt_1_2_1_7_4  -0.038047589313045055
    rx_2_2    cone_dt_1_2_1_7_5  0.0541265877365274
    rx_2_2    cone_dt_1_2_1_8_0  -0.031249999999999986
    rx_2_2    cone_dt_1_2_1_8_1  -0.049584583768202226
    rx_2_2    cone_dt_1_2_1_8_2  -0.038047589313045055
    rx_2_2    cone_dt_1_2_1_8_3  -0.02391771452281812
    rx_2_2    cone_dt_1_2_1_8_4  -0.00815788701375322
    rx_2_2    cone_dt_1_2_1_8_5  0.0625
    rx_2_2    cone_dt_1_2_1_9_0  -0.0541265877365274
    rx_2_2    cone_dt_1_2_1_9_1  -0.023917714522818125
    rx_2_2    cone_dt_1_2_1_9_2  -0.008157887013753265
    rx_2_2    cone_dt_1_2_1_9_3  0.008157887013753216
    rx_2_2    cone_dt_1_2_1_9_4  0.023917714522818052
    rx_2_2    cone_dt_1_2_1_9_5  0.05412658773652744
    rx_2_2    cone_dt_1_2_1_10_0  -0.0625
    rx_2_2    cone_dt_1_2_1_10_1  0.008157887013753216
    rx_2_2    cone_dt_1_2_1_10_2  0.023917714522818087
    rx_2_2    cone_dt_1_2_1_10_3  0.038047589313045034
    rx_2_2    cone_dt_1_2_1_10_4  0.04958458376820218
    rx_2_2    cone_dt_1_2_1_10_5  0.03125000000000003
    rx_2_2    cone_dt_1_2_1_11_0  -0.05412658773652744
    rx_2_2    cone_dt_1_2_1_11_1  0.03804758931304499
    rx_2_2    cone_dt_1_2_1_11_2  0.04958458376820216
    rx_2_2    cone_dt_1_2_1_11_3  0.05774247078195542
    rx_2_2    cone_dt_1_2_1_11_4  0.06196530383586314
    rx_2_2    cone_dt_1_2_2_0_0  -0.46874999999999994
    rx_2_2    cone_dt_1_2_2_0_1  0.8661370617293315
    rx_2_2    cone_dt_1_2_2_0_2  0.9294795575379472
    rx_2_2    cone_dt_1_2_2_0_3  0.9294795575379474
    rx_2_2    cone_dt_1_2_2_0_4  0.8661370617293314
    rx_2_2    cone_dt_1_2_2_0_5  -0.46874999999999994
    rx_2_2    cone_dt_1_2_2_1_1  0.9294795575379472
    rx_2_2    cone_dt_1_2_2_1_2  0.8661370617293315
    rx_2_2    cone_dt_1_2_2_1_3  0.743768756523033
    rx_2_2    cone_dt_1_2_2_1_4  0.5707138396956757
    rx_2_2    cone_dt_1_2_2_1_5  -0.8118988160479111
    rx_2_2    cone_dt_1_2_2_2_0  0.46874999999999994
    rx_2_2    cone_dt_1_2_2_2_1  0.743768756523033
    rx_2_2    cone_dt_1_2_2_2_2  0.5707138396956757
    rx_2_2    cone_dt_1_2_2_2_3  0.35876571784227174
    rx_2_2    cone_dt_1_2_2_2_4  0.12236830520629864
    rx_2_2    cone_dt_1_2_2_2_5  -0.9375
    rx_2_2    cone_dt_1_2_2_3_0  0.8118988160479113
    rx_2_2    cone_dt_1_2_2_3_1  0.3587657178422717
    rx_2_2    cone_dt_1_2_2_3_2  0.12236830520629817
    rx_2_2    cone_dt_1_2_2_3_3  -0.12236830520629804
    rx_2_2    cone_dt_1_2_2_3_4  -0.35876571784227235
    rx_2_2    cone_dt_1_2_2_3_5  -0.811898816047911
    rx_2_2    cone_dt_1_2_2_4_0  0.9375
    rx_2_2    cone_dt_1_2_2_4_1  -0.12236830520629814
    rx_2_2    cone_dt_1_2_2_4_2  -0.35876571784227174
    rx_2_2    cone_dt_1_2_2_4_3  -0.5707138396956755
    rx_2_2    cone_dt_1_2_2_4_4  -0.7437687565230329
    rx_2_2    cone_dt_1_2_2_4_5  -0.46875000000000033
    rx_2_2    cone_dt_1_2_2_5_0  0.811898816047911
    rx_2_2    cone_dt_1_2_2_5_1  -0.5707138396956758
    rx_2_2    cone_dt_1_2_2_5_2  -0.7437687565230329
    rx_2_2    cone_dt_1_2_2_5_3  -0.8661370617293315
    rx_2_2    cone_dt_1_2_2_5_4  -0.9294795575379474
    rx_2_2    cone_dt_1_2_2_6_0  0.46874999999999994
    rx_2_2    cone_dt_1_2_2_6_1  -0.8661370617293315
    rx_2_2    cone_dt_1_2_2_6_2  -0.9294795575379474
    rx_2_2    cone_dt_1_2_2_6_3  -0.9294795575379472
    rx_2_2    cone_dt_1_2_2_6_4  -0.8661370617293314
    rx_2_2    cone_dt_1_2_2_6_5  0.4687500000000001
    rx_2_2    cone_dt_1_2_2_7_1  -0.9294795575379472
    rx_2_2    cone_dt_1_2_2_7_2  -0.8661370617293312
    rx_2_2    cone_dt_1_2_2_7_3  -0.7437687565230334
    rx_2_2    cone_dt_1_2_2_7_4  -0.5707138396956758
    rx_2_2    cone_dt_1_2_2_7_5  0.811898816047911
    rx_2_2    cone_dt_1_2_2_8_0  -0.4687499999999998
    rx_2_2    cone_dt_1_2_2_8_1  -0.7437687565230334
    rx_2_2    cone_dt_1_2_2_8_2  -0.5707138396956758
    rx_2_2    cone_dt_1_2_2_8_3  -0.3587657178422718
    rx_2_2    cone_dt_1_2_2_8_4  -0.1223683052062983
    rx_2_2    cone_dt_1_2_2_8_5  0.9375
    rx_2_2    cone_dt_1_2_2_9_0  -0.811898816047911
    rx_2_2    cone_dt_1_2_2_9_1  -0.3587657178422719
    rx_2_2    cone_dt_1_2_2_9_2  -0.12236830520629897
    rx_2_2    cone_dt_1_2_2_9_3  0.12236830520629824
    rx_2_2    cone_dt_1_2_2_9_4  0.3587657178422708
    rx_2_2    cone_dt_1_2_2_9_5  0.8118988160479116
    rx_2_2    cone_dt_1_2_2_10_0  -0.9375
    rx_2_2    cone_dt_1_2_2_10_1  0.12236830520629824
    rx_2_2    cone_dt_1_2_2_10_2  0.3587657178422713
    rx_2_2    cone_dt_1_2_2_10_3  0.5707138396956755
    rx_2_2    cone_dt_1_2_2_10_4  0.7437687565230326
    rx_2_2    cone_dt_1_2_2_10_5  0.46875000000000044
    rx_2_2    cone_dt_1_2_2_11_0  -0.8118988160479116
    rx_2_2    cone_dt_1_2_2_11_1  0.5707138396956749
    rx_2_2    cone_dt_1_2_2_11_2  0.7437687565230324
    rx_2_2    cone_dt_1_2_2_11_3  0.8661370617293314
    rx_2_2    cone_dt_1_2_2_11_4  0.9294795575379471
    rx_2_2    los_dt_0_2_0_1_6_1  0.0625
    rx_2_2    los_dt_0_2_0_1_7_1  0.054126587736527426
    rx_2_2    los_dt_0_2_0_1_8_1  0.03125000000000003
    rx_2_2    los_0_2_0_2_6_1  1
    rx_2_2    los_dt_0_2_0_2_6_1  0.9375
    rx_2_2    los_0_2_0_2_7_1  0.8660254037844388
    rx_2_2    los_dt_0_2_0_2_7_1  0.8118988160479114
    rx_2_2    los_0_2_0_2_8_1  0.5000000000000004
    rx_2_2    los_dt_0_2_0_2_8_1  0.46875000000000044
    rx_2_2    los_dt_1_2_0_1_0_1  -0.0625
    rx_2_2    los_dt_1_2_0_1_1_1  -0.05412658773652742
    rx_2_2    los_dt_1_2_0_1_2_1  -0.03125000000000001
    rx_2_2    los_dt_1_2_0_1_4_1  0.031249999999999986
    rx_2_2    los_dt_1_2_0_1_5_1  0.05412658773652742
    rx_2_2    los_dt_1_2_0_1_6_1  0.0625
    rx_2_2    los_dt_1_2_0_1_7_1  0.054126587736527426
    rx_2_2    los_dt_1_2_0_1_8_1  0.03125000000000003
    rx_2_2    los_dt_1_2_0_1_10_1  -0.03125000000000001
    rx_2_2    los_dt_1_2_0_1_11_1  -0.0541265877365274
    rx_2_2    los_1_2_0_2_0_1  -1
    rx_2_2    los_dt_1_2_0_2_0_1  -0.9375
    rx_2_2    los_1_2_0_2_1_1  -0.8660254037844387
    rx_2_2    los_dt_1_2_0_2_1_1  -0.8118988160479113
    rx_2_2    los_1_2_0_2_2_1  -0.5000000000000001
    rx_2_2    los_dt_1_2_0_2_2_1  -0.4687500000000001
    rx_2_2    los_1_2_0_2_4_1  0.4999999999999998
    rx_2_2    los_dt_1_2_0_2_4_1  0.4687499999999998
    rx_2_2    los_1_2_0_2_5_1  0.8660254037844387
    rx_2_2    los_dt_1_2_0_2_5_1  0.8118988160479113
    rx_2_2    los_1_2_0_2_6_1  1
    rx_2_2    los_dt_1_2_0_2_6_1  0.9375
    rx_2_2    los_1_2_0_2_7_1  0.8660254037844388
    rx_2_2    los_dt_1_2_0_2_7_1  0.8118988160479114
    rx_2_2    los_1_2_0_2_8_1  0.5000000000000004
    rx_2_2    los_dt_1_2_0_2_8_1  0.46875000000000044
    rx_2_2    los_1_2_0_2_10_1  -0.5000000000000001
    rx_2_2    los_dt_1_2_0_2_10_1  -0.4687500000000001
    rx_2_2    los_1_2_0_2_11_1  -0.8660254037844384
    rx_2_2    los_dt_1_2_0_2_11_1  -0.811898816047911
    rx_2_2    los_dt_0_2_1_1_0_1  -0.0625
    rx_2_2    los_dt_0_2_1_1_1_1  -0.05412658773652742
    rx_2_2    los_dt_0_2_1_1_2_1  -0.03125000000000001
    rx_2_2    los_dt_0_2_1_1_4_1  0.031249999999999986
    rx_2_2    los_dt_0_2_1_1_11_1  -0.0541265877365274
    rx_2_2    los_0_2_1_2_0_1  -1
    rx_2_2    los_dt_0_2_1_2_0_1  -0.9375
    rx_2_2    los_0_2_1_2_1_1  -0.8660254037844387
    rx_2_2    los_dt_0_2_1_2_1_1  -0.8118988160479113
    rx_2_2    los_0_2_1_2_2_1  -0.5000000000000001
    rx_2_2    los_dt_0_2_1_2_2_1  -0.4687500000000001
    rx_2_2    los_0_2_1_2_4_1  0.4999999999999998
    rx_2_2    los_dt_0_2_1_2_4_1  0.4687499999999998
    rx_2_2    los_0_2_1_2_11_1  -0.8660254037844384
    rx_2_2    los_dt_0_2_1_2_11_1  -0.811898816047911
    rx_2_2    los_dt_1_2_1_1_0_1  -0.0625
    rx_2_2    los_dt_1_2_1_1_1_1  -0.05412658773652742
    rx_2_2    los_dt_1_2_1_1_2_1  -0.03125000000000001
    rx_2_2    los_dt_1_2_1_1_4_1  0.031249999999999986
    rx_2_2    los_dt_1_2_1_1_5_1  0.05412658773652742
    rx_2_2    los_dt_1_2_1_1_6_1  0.0625
    rx_2_2    los_dt_1_2_1_1_7_1  0.054126587736527426
    rx_2_2    los_dt_1_2_1_1_8_1  0.03125000000000003
    rx_2_2    los_dt_1_2_1_1_10_1  -0.03125000000000001
    rx_2_2    los_dt_1_2_1_1_11_1  -0.0541265877365274
    rx_2_2    los_1_2_1_2_0_1  -1
    rx_2_2    los_dt_1_2_1_2_0_1  -0.9375
    rx_2_2    los_1_2_1_2_1_1  -0.8660254037844387
    rx_2_2    los_dt_1_2_1_2_1_1  -0.8118988160479113
    rx_2_2    los_1_2_1_2_2_1  -0.5000000000000001
    rx_2_2    los_dt_1_2_1_2_2_1  -0.4687500000000001
    rx_2_2    los_1_2_1_2_4_1  0.4999999999999998
    rx_2_2    los_dt_1_2_1_2_4_1  0.4687499999999998
    rx_2_2    los_1_2_1_2_5_1  0.8660254037844387
    rx_2_2    los_dt_1_2_1_2_5_1  0.8118988160479113
    rx_2_2    los_1_2_1_2_6_1  1
    rx_2_2    los_dt_1_2_1_2_6_1  0.9375
    rx_2_2    los_1_2_1_2_7_1  0.8660254037844388
    rx_2_2    los_dt_1_2_1_2_7_1  0.8118988160479114
    rx_2_2    los_1_2_1_2_8_1  0.5000000000000004
    rx_2_2    los_dt_1_2_1_2_8_1  0.46875000000000044
    rx_2_2    los_1_2_1_2_10_1  -0.5000000000000001
    rx_2_2    los_dt_1_2_1_2_10_1  -0.4687500000000001
    rx_2_2    los_1_2_1_2_11_1  -0.8660254037844384
    rx_2_2    los_dt_1_2_1_2_11_1  -0.811898816047911
    rx_2_2    los_dt_0_2_2_1_0_1  -0.0625
    rx_2_2    los_dt_0_2_2_1_1_1  -0.05412658773652742
    rx_2_2    los_dt_0_2_2_1_2_1  -0.03125000000000001
    rx_2_2    los_dt_0_2_2_1_10_1  -0.03125000000000001
    rx_2_2    los_dt_0_2_2_1_11_1  -0.0541265877365274
    rx_2_2    los_dt_0_2_2_1_13_1  -0.06114685644493382
    rx_2_2    los_0_2_2_2_0_1  -1
    rx_2_2    los_dt_0_2_2_2_0_1  -0.9375
    rx_2_2    los_0_2_2_2_1_1  -0.8660254037844387
    rx_2_2    los_dt_0_2_2_2_1_1  -0.8118988160479113
    rx_2_2    los_0_2_2_2_2_1  -0.5000000000000001
    rx_2_2    los_dt_0_2_2_2_2_1  -0.4687500000000001
    rx_2_2    los_0_2_2_2_10_1  -0.5000000000000001
    rx_2_2    los_dt_0_2_2_2_10_1  -0.4687500000000001
    rx_2_2    los_0_2_2_2_11_1  -0.8660254037844384
    rx_2_2    los_dt_0_2_2_2_11_1  -0.811898816047911
    rx_2_2    los_0_2_2_2_13_1  -0.9783497031189411
    rx_2_2    los_dt_0_2_2_2_13_1  -0.9172028466740073
    rx_2_2    los_dt_1_2_2_1_0_1  -0.0625
    rx_2_2    los_dt_1_2_2_1_1_1  -0.05412658773652742
    rx_2_2    los_dt_1_2_2_1_2_1  -0.03125000000000001
    rx_2_2    los_dt_1_2_2_1_5_1  0.05412658773652742
    rx_2_2    los_dt_1_2_2_1_6_1  0.0625
    rx_2_2    los_dt_1_2_2_1_7_1  0.054126587736527426
    rx_2_2    los_dt_1_2_2_1_8_1  0.03125000000000003
    rx_2_2    los_dt_1_2_2_1_10_1  -0.03125000000000001
    rx_2_2    los_dt_1_2_2_1_11_1  -0.0541265877365274
    rx_2_2    los_dt_1_2_2_1_12_1  0.009685485552825756
    rx_2_2    los_dt_1_2_2_1_13_1  -0.06114685644493382
    rx_2_2    los_dt_1_2_2_1_14_1  -0.01572711573530946
    rx_2_2    los_dt_1_2_2_1_15_1  0.061159361561671816
    rx_2_2    los_1_2_2_2_0_1  -1
    rx_2_2    los_dt_1_2_2_2_0_1  -0.9375
    rx_2_2    los_1_2_2_2_1_1  -0.8660254037844387
    rx_2_2    los_dt_1_2_2_2_1_1  -0.8118988160479113
    rx_2_2    los_1_2_2_2_2_1  -0.5000000000000001
    rx_2_2    los_dt_1_2_2_2_2_1  -0.4687500000000001
    rx_2_2    los_1_2_2_2_5_1  0.8660254037844387
    rx_2_2    los_dt_1_2_2_2_5_1  0.8118988160479113
    rx_2_2    los_1_2_2_2_6_1  1
    rx_2_2    los_dt_1_2_2_2_6_1  0.9375
    rx_2_2    los_1_2_2_2_7_1  0.8660254037844388
    rx_2_2    los_dt_1_2_2_2_7_1  0.8118988160479114
    rx_2_2    los_1_2_2_2_8_1  0.5000000000000004
    rx_2_2    los_dt_1_2_2_2_8_1  0.46875000000000044
    rx_2_2    los_1_2_2_2_10_1  -0.5000000000000001
    rx_2_2    los_dt_1_2_2_2_10_1  -0.4687500000000001
    rx_2_2    los_1_2_2_2_11_1  -0.8660254037844384
    rx_2_2    los_dt_1_2_2_2_11_1  -0.811898816047911
    rx_2_2    los_1_2_2_2_12_1  0.1549677688452121
    rx_2_2    los_dt_1_2_2_2_12_1  0.14528228329238635
    rx_2_2    los_1_2_2_2_13_1  -0.9783497031189411
    rx_2_2    los_dt_1_2_2_2_13_1  -0.9172028466740073
    rx_2_2    los_1_2_2_2_14_1  -0.25163385176495134
    rx_2_2    los_dt_1_2_2_2_14_1  -0.23590673602964188
    rx_2_2    los_1_2_2_2_15_1  0.978549784986749
    rx_2_2    los_dt_1_2_2_2_15_1  0.9173904234250773
    rx_2_2    seg_2_0_1_1_1  -1
    rx_2_2    seg_2_0_1_3_1  1
    rx_2_2    seg_2_0_2_1_0  -1
    rx_2_2    seg_2_0_2_3_0  1
    rx_2_2    seg_2_1_1_1_1  -1
    rx_2_2    seg_2_1_1_3_1  1
    rx_2_2    seg_2_1_2_1_0  -1
    rx_2_2    seg_2_1_2_3_0  1
    rx_2_2    seg_2_2_1_0_1  0.1549677688452121
    rx_2_2    seg_2_2_1_2_1  -0.9783497031189413
    rx_2_2    seg_2_2_1_3_1  -1
    rx_2_2    seg_2_2_1_4_1  -0.25163385176495134
    rx_2_2    seg_2_2_2_0_0  0.1549677688452121
    rx_2_2    seg_2_2_2_2_0  -0.9783497031189413
    rx_2_2    seg_2_2_2_3_0  -1
    rx_2_2    seg_2_2_2_4_0  -0.25163385176495134
    rx_2_2    sweep_0_2_1_xp_2  1
    rx_2_2    sweep_0_2_1_xn_2  -1
    rx_2_2    sweep_1_2_1_xp_2  1
    rx_2_2    sweep_1_2_1_xn_2  -1
    rx_2_2    sweep_0_2_2_xp_0  1
    rx_2_2    sweep_0_2_2_xp_1  1
    rx_2_2    sweep_0_2_2_xn_0  -1
    rx_2_2    sweep_0_2_2_xn_1  -1
    rx_2_2    sweep_1_2_2_xp_0  1
    rx_2_2    sweep_1_2_2_xp_1  1
    rx_2_2    sweep_1_2_2_xn_0  -1
    rx_2_2    sweep_1_2_2_xn_1  -1
    rx_2_2    target_0_2_1  1
    rx_2_2    target_0_2_3  -1
    rx_2_2    target_1_2_1  1
    rx_2_2    target_1_2_3  -1
    ry_2_2    dy_def_2_1  -1
    ry_2_2    dy_def_2_2  1
    ry_2_2    cone_0_2_2_0_0  -0.8660254037844387
    ry_2_2    cone_0_2_2_0_1  -0.38268343236508895
    ry_2_2    cone_0_2_2_0_5  0.8660254037844387
    ry_2_2    cone_0_2_2_1_0  -1
    ry_2_2    cone_0_2_2_1_5  0.5000000000000001
    ry_2_2    cone_0_2_2_2_0  -0.8660254037844387
    ry_2_2    cone_0_2_2_3_0  -0.4999999999999998
    ry_2_2    cone_0_2_2_3_5  -0.5000000000000003
    ry_2_2    cone_0_2_2_4_5  -0.8660254037844385
    ry_2_2    cone_0_2_2_5_0  0.5000000000000004
    ry_2_2    cone_0_2_2_5_3  0.38268343236509106
    ry_2_2    cone_0_2_2_5_4  0.1305261922200492
    ry_2_2    cone_0_2_2_5_5  -1
    ry_2_2    cone_0_2_2_6_0  0.8660254037844387
    ry_2_2    cone_0_2_2_6_1  0.3826834323650905
    ry_2_2    cone_0_2_2_6_2  0.1305261922200499
    ry_2_2    cone_0_2_2_6_3  -0.13052619222005132
    ry_2_2    cone_0_2_2_6_4  -0.3826834323650906
    ry_2_2    cone_0_2_2_6_5  -0.8660254037844386
    ry_2_2    cone_0_2_2_7_0  1
    ry_2_2    cone_0_2_2_7_1  -0.1305261922200525
    ry_2_2    cone_0_2_2_7_2  -0.3826834323650897
    ry_2_2    cone_0_2_2_7_3  -0.6087614290087194
    ry_2_2    cone_0_2_2_7_4  -0.7933533402912364
    ry_2_2    cone_0_2_2_7_5  -0.5000000000000006
    ry_2_2    cone_0_2_2_8_0  0.8660254037844387
    ry_2_2    cone_0_2_2_8_1  -0.6087614290087197
    ry_2_2    cone_0_2_2_8_2  -0.7933533402912362
    ry_2_2    cone_0_2_2_8_3  -0.9238795325112862
    ry_2_2    cone_0_2_2_8_4  -0.9914448613738106
    ry_2_2    cone_0_2_2_9_0  0.5000000000000006
    ry_2_2    cone_0_2_2_9_1  -0.9238795325112862
    ry_2_2    cone_0_2_2_9_2  -0.9914448613738105
    ry_2_2    cone_0_2_2_9_3  -0.9914448613738105
    ry_2_2    cone_0_2_2_9_4  -0.9238795325112876
    ry_2_2    cone_0_2_2_9_5  0.4999999999999994
    ry_2_2    cone_0_2_2_10_1  -0.9914448613738106
    ry_2_2    cone_0_2_2_10_2  -0.9238795325112864
    ry_2_2    cone_0_2_2_10_3  -0.7933533402912362
    ry_2_2    cone_0_2_2_10_4  -0.6087614290087204
    ry_2_2    cone_0_2_2_10_5  0.8660254037844384
    ry_2_2    cone_0_2_2_11_0  -0.4999999999999994
    ry_2_2    cone_0_2_2_11_1  -0.7933533402912344
    ry_2_2    cone_0_2_2_11_2  -0.6087614290087223
    ry_2_2    cone_0_2_2_11_3  -0.38268343236509084
    ry_2_2    cone_0_2_2_11_5  1
    ry_2_2    cone_1_2_2_0_0  -0.8660254037844387
    ry_2_2    cone_1_2_2_0_1  -0.38268343236508895
    ry_2_2    cone_1_2_2_0_2  -0.13052619222005205
    ry_2_2    cone_1_2_2_0_3  0.13052619222005113
    ry_2_2    cone_1_2_2_0_4  0.382683432365091
    ry_2_2    cone_1_2_2_0_5  0.8660254037844387
    ry_2_2    cone_1_2_2_1_0  -1
    ry_2_2    cone_1_2_2_1_1  0.13052619222005232
    ry_2_2    cone_1_2_2_1_2  0.38268343236508967
    ry_2_2    cone_1_2_2_1_3  0.6087614290087202
    ry_2_2    cone_1_2_2_1_4  0.7933533402912356
    ry_2_2    cone_1_2_2_1_5  0.5000000000000001
    ry_2_2    cone_1_2_2_2_0  -0.8660254037844387
    ry_2_2    cone_1_2_2_2_1  0.6087614290087201
    ry_2_2    cone_1_2_2_2_2  0.7933533402912354
    ry_2_2    cone_1_2_2_2_3  0.9238795325112866
    ry_2_2    cone_1_2_2_2_4  0.9914448613738106
    ry_2_2    cone_1_2_2_3_0  -0.4999999999999998
    ry_2_2    cone_1_2_2_3_1  0.9238795325112867
    ry_2_2    cone_1_2_2_3_2  0.9914448613738105
    ry_2_2    cone_1_2_2_3_3  0.9914448613738105
    ry_2_2    cone_1_2_2_3_4  0.9238795325112867
    ry_2_2    cone_1_2_2_3_5  -0.5000000000000003
    ry_2_2    cone_1_2_2_4_1  0.9914448613738104
    ry_2_2    cone_1_2_2_4_2  0.9238795325112867
    ry_2_2    cone_1_2_2_4_3  0.793353340291235
    ry_2_2    cone_1_2_2_4_4  0.6087614290087209
    ry_2_2    cone_1_2_2_4_5  -0.8660254037844385
    ry_2_2    cone_1_2_2_5_0  0.5000000000000004
    ry_2_2    cone_1_2_2_5_1  0.7933533402912348
    ry_2_2    cone_1_2_2_5_2  0.6087614290087203
    ry_2_2    cone_1_2_2_5_3  0.38268343236509106
    ry_2_2    cone_1_2_2_5_4  0.1305261922200492
    ry_2_2    cone_1_2_2_5_5  -1
    ry_2_2    cone_1_2_2_6_0  0.8660254037844387
    ry_2_2    cone_1_2_2_6_1  0.3826834323650905
    ry_2_2    cone_1_2_2_6_2  0.1305261922200499
    ry_2_2    cone_1_2_2_6_3  -0.13052619222005132
    ry_2_2    cone_1_2_2_6_4  -0.3826834323650906
    ry_2_2    cone_1_2_2_6_5  -0.8660254037844386
    ry_2_2    cone_1_2_2_7_0  1
    ry_2_2    cone_1_2_2_7_1  -0.1305261922200525
    ry_2_2    cone_1_2_2_7_2  -0.3826834323650897
    ry_2_2    cone_1_2_2_7_3  -0.6087614290087194
    ry_2_2    cone_1_2_2_7_4  -0.7933533402912364
    ry_2_2    cone_1_2_2_7_5  -0.5000000000000006
    ry_2_2    cone_1_2_2_8_0  0.8660254037844387
    ry_2_2    cone_1_2_2_8_1  -0.6087614290087197
    ry_2_2    cone_1_2_2_8_2  -0.7933533402912362
    ry_2_2    cone_1_2_2_8_3  -0.9238795325112862
    ry_2_2    cone_1_2_2_8_4  -0.9914448613738106
    ry_2_2    cone_1_2_2_9_0  0.5000000000000006
    ry_2_2    cone_1_2_2_9_1  -0.9238795325112862
    ry_2_2    cone_1_2_2_9_2  -0.9914448613738105
    ry_2_2    cone_1_2_2_9_3  -0.9914448613738105
    ry_2_2    cone_1_2_2_9_4  -0.9238795325112876
    ry_2_2    cone_1_2_2_9_5  0.4999999999999994
    ry_2_2    cone_1_2_2_10_1  -0.9914448613738106
    ry_2_2    cone_1_2_2_10_2  -0.9238795325112864
    ry_2_2    cone_1_2_2_10_3  -0.7933533402912362
    ry_2_2    cone_1_2_2_10_4  -0.6087614290087204
    ry_2_2    cone_1_2_2_10_5  0.8660254037844384
    ry_2_2    cone_1_2_2_11_0  -0.4999999999999994
    ry_2_2    cone_1_2_2_11_1  -0.7933533402912344
    ry_2_2    cone_1_2_2_11_2  -0.6087614290087223
    ry_2_2    cone_1_2_2_11_3  -0.38268343236509084
    ry_2_2    cone_1_2_2_11_4  -0.13052619222005102
    ry_2_2    cone_1_2_2_11_5  1
    ry_2_2    cone_dt_1_2_1_0_0  -0.05412658773652742
    ry_2_2    cone_dt_1_2_1_0_1  -0.02391771452281811
    ry_2_2    cone_dt_1_2_1_0_2  -0.008157887013753208
    ry_2_2    cone_dt_1_2_1_0_3  0.008157887013753208
    ry_2_2    cone_dt_1_2_1_0_4  0.023917714522818115
    ry_2_2    cone_dt_1_2_1_0_5  0.05412658773652742
    ry_2_2    cone_dt_1_2_1_1_0  -0.0625
    ry_2_2    cone_dt_1_2_1_1_1  0.008157887013753208
    ry_2_2    cone_dt_1_2_1_1_2  0.02391771452281811
    ry_2_2    cone_dt_1_2_1_1_3  0.03804758931304505
    ry_2_2    cone_dt_1_2_1_1_4  0.0495845837682022
    ry_2_2    cone_dt_1_2_1_1_5  0.03125000000000001
    ry_2_2    cone_dt_1_2_1_2_0  -0.05412658773652742
    ry_2_2    cone_dt_1_2_1_2_1  0.03804758931304505
    ry_2_2    cone_dt_1_2_1_2_2  0.0495845837682022
    ry_2_2    cone_dt_1_2_1_2_3  0.05774247078195542
    ry_2_2    cone_dt_1_2_1_2_4  0.06196530383586315
    ry_2_2    cone_dt_1_2_1_3_0  -0.031249999999999997
    ry_2_2    cone_dt_1_2_1_3_1  0.05774247078195543
    ry_2_2    cone_dt_1_2_1_3_2  0.06196530383586315
    ry_2_2    cone_dt_1_2_1_3_3  0.06196530383586315
    ry_2_2    cone_dt_1_2_1_3_4  0.0577424707819554
    ry_2_2    cone_dt_1_2_1_3_5  -0.031250000000000014
    ry_2_2    cone_dt_1_2_1_4_1  0.06196530383586315
    ry_2_2    cone_dt_1_2_1_4_2  0.05774247078195542
    ry_2_2    cone_dt_1_2_1_4_3  0.049584583768202205
    ry_2_2    cone_dt_1_2_1_4_4  0.03804758931304504
    ry_2_2    cone_dt_1_2_1_4_5  -0.0541265877365274
    ry_2_2    cone_dt_1_2_1_5_0  0.031250000000000014
    ry_2_2    cone_dt_1_2_1_5_1  0.049584583768202184
    ry_2_2    cone_dt_1_2_1_5_2  0.03804758931304504
    ry_2_2    cone_dt_1_2_1_5_3  0.023917714522818094
    ry_2_2    cone_dt_1_2_1_5_4  0.00815788701375322
    ry_2_2    cone_dt_1_2_1_5_5  -0.0625
    ry_2_2    cone_dt_1_2_1_6_0  0.05412658773652742
    ry_2_2    cone_dt_1_2_1_6_1  0.023917714522818094
    ry_2_2    cone_dt_1_2_1_6_2  0.00815788701375322
    ry_2_2    cone_dt_1_2_1_6_3  -0.008157887013753203
    ry_2_2    cone_dt_1_2_1_6_4  -0.023917714522818136
    ry_2_2    cone_dt_1_2_1_6_5  -0.05412658773652741
    ry_2_2    cone_dt_1_2_1_7_0  0.0625
    ry_2_2    cone_dt_1_2_1_7_1  -0.008157887013753203
    ry_2_2    cone_dt_1_2_1_7_2  -0.023917714522818125
    ry_2_2    cone_dt_1_2_1_7_3  -0.03804758931304501
    ry_2_2    cone_dt_1_2_1_7_4  -0.049584583768202184
    ry_2_2    cone_dt_1_2_1_7_5  -0.03125000000000003
    ry_2_2    cone_dt_1_2_1_8_0  0.05412658773652742
    ry_2_2    cone_dt_1_2_1_8_1  -0.03804758931304501
    ry_2_2    cone_dt_1_2_1_8_2  -0.049584583768202184
    ry_2_2    cone_dt_1_2_1_8_3  -0.05774247078195542
    ry_2_2    cone_dt_1_2_1_8_4  -0.06196530383586316
    ry_2_2    cone_dt_1_2_1_9_0  0.03125000000000003
    ry_2_2    cone_dt_1_2_1_9_1  -0.057742470781955414
    ry_2_2    cone_dt_1_2_1_9_2  -0.06196530383586314
    ry_2_2    cone_dt_1_2_1_9_3  -0.06196530383586315
    ry_2_2    cone_dt_1_2_1_9_4  -0.05774247078195544
    ry_2_2    cone_dt_1_2_1_9_5  0.031249999999999962
    ry_2_2    cone_dt_1_2_1_10_1  -0.06196530383586315
    ry_2_2    cone_dt_1_2_1_10_2  -0.05774247078195543
    ry_2_2    cone_dt_1_2_1_10_3  -0.049584583768202205
    ry_2_2    cone_dt_1_2_1_10_4  -0.03804758931304507
    ry_2_2    cone_dt_1_2_1_10_5  0.0541265877365274
    ry_2_2    cone_dt_1_2_1_11_0  -0.031249999999999962
    ry_2_2    cone_dt_1_2_1_11_1  -0.04958458376820223
    ry_2_2    cone_dt_1_2_1_11_2  -0.038047589313045076
    ry_2_2    cone_dt_1_2_1_11_3  -0.02391771452281814
    ry_2_2    cone_dt_1_2_1_11_4  -0.008157887013753293
    ry_2_2    cone_dt_1_2_1_11_5  0.0625
    ry_2_2    cone_dt_1_2_2_0_0  -0.8118988160479113
    ry_2_2    cone_dt_1_2_2_0_1  -0.3587657178422717
    ry_2_2    cone_dt_1_2_2_0_2  -0.12236830520629811
    ry_2_2    cone_dt_1_2_2_0_3  0.12236830520629811
    ry_2_2    cone_dt_1_2_2_0_4  0.35876571784227174
    ry_2_2    cone_dt_1_2_2_0_5  0.8118988160479113
    ry_2_2    cone_dt_1_2_2_1_0  -0.9375
    ry_2_2    cone_dt_1_2_2_1_1  0.12236830520629811
    ry_2_2    cone_dt_1_2_2_1_2  0.3587657178422717
    ry_2_2    cone_dt_1_2_2_1_3  0.5707138396956757
    ry_2_2    cone_dt_1_2_2_1_4  0.743768756523033
    ry_2_2    cone_dt_1_2_2_1_5  0.4687500000000001
    ry_2_2    cone_dt_1_2_2_2_0  -0.8118988160479113
    ry_2_2    cone_dt_1_2_2_2_1  0.5707138396956757
    ry_2_2    cone_dt_1_2_2_2_2  0.743768756523033
    ry_2_2    cone_dt_1_2_2_2_3  0.8661370617293314
    ry_2_2    cone_dt_1_2_2_2_4  0.9294795575379472
    ry_2_2    cone_dt_1_2_2_3_0  -0.46874999999999994
    ry_2_2    cone_dt_1_2_2_3_1  0.8661370617293315
    ry_2_2    cone_dt_1_2_2_3_2  0.9294795575379472
    ry_2_2    cone_dt_1_2_2_3_3  0.9294795575379472
    ry_2_2    cone_dt_1_2_2_3_4  0.866137061729331
    ry_2_2    cone_dt_1_2_2_3_5  -0.4687500000000002
    ry_2_2    cone_dt_1_2_2_4_1  0.9294795575379472
    ry_2_2    cone_dt_1_2_2_4_2  0.8661370617293314
    ry_2_2    cone_dt_1_2_2_4_3  0.7437687565230331
    ry_2_2    cone_dt_1_2_2_4_4  0.5707138396956756
    ry_2_2    cone_dt_1_2_2_4_5  -0.811898816047911
    ry_2_2    cone_dt_1_2_2_5_0  0.4687500000000002
    ry_2_2    cone_dt_1_2_2_5_1  0.7437687565230328
    ry_2_2    cone_dt_1_2_2_5_2  0.5707138396956756
    ry_2_2    cone_dt_1_2_2_5_3  0.3587657178422714
    ry_2_2    cone_dt_1_2_2_5_4  0.1223683052062983
    ry_2_2    cone_dt_1_2_2_5_5  -0.9375
    ry_2_2    cone_dt_1_2_2_6_0  0.8118988160479113
    ry_2_2    cone_dt_1_2_2_6_1  0.3587657178422714
    ry_2_2    cone_dt_1_2_2_6_2  0.1223683052062983
    ry_2_2    cone_dt_1_2_2_6_3  -0.12236830520629804
    ry_2_2    cone_dt_1_2_2_6_4  -0.358765717842272
    ry_2_2    cone_dt_1_2_2_6_5  -0.8118988160479111
    ry_2_2    cone_dt_1_2_2_7_0  0.9375
    ry_2_2    cone_dt_1_2_2_7_1  -0.12236830520629804
    ry_2_2    cone_dt_1_2_2_7_2  -0.3587657178422719
    ry_2_2    cone_dt_1_2_2_7_3  -0.5707138396956752
    ry_2_2    cone_dt_1_2_2_7_4  -0.7437687565230328
    ry_2_2    cone_dt_1_2_2_7_5  -0.46875000000000044
    ry_2_2    cone_dt_1_2_2_8_0  0.8118988160479113
    ry_2_2    cone_dt_1_2_2_8_1  -0.5707138396956752
    ry_2_2    cone_dt_1_2_2_8_2  -0.7437687565230328
    ry_2_2    cone_dt_1_2_2_8_3  -0.8661370617293314
    ry_2_2    cone_dt_1_2_2_8_4  -0.9294795575379474
    ry_2_2    cone_dt_1_2_2_9_0  0.46875000000000044
    ry_2_2    cone_dt_1_2_2_9_1  -0.8661370617293312
    ry_2_2    cone_dt_1_2_2_9_2  -0.9294795575379471
    ry_2_2    cone_dt_1_2_2_9_3  -0.9294795575379472
    ry_2_2    cone_dt_1_2_2_9_4  -0.8661370617293316
    ry_2_2    cone_dt_1_2_2_9_5  0.46874999999999944
    ry_2_2    cone_dt_1_2_2_10_1  -0.9294795575379472
    ry_2_2    cone_dt_1_2_2_10_2  -0.8661370617293315
    ry_2_2    cone_dt_1_2_2_10_3  -0.7437687565230331
    ry_2_2    cone_dt_1_2_2_10_4  -0.570713839695676
    ry_2_2    cone_dt_1_2_2_10_5  0.811898816047911
    ry_2_2    cone_dt_1_2_2_11_0  -0.46874999999999944
    ry_2_2    cone_dt_1_2_2_11_1  -0.7437687565230335
    ry_2_2    cone_dt_1_2_2_11_2  -0.5707138396956761
    ry_2_2    cone_dt_1_2_2_11_3  -0.35876571784227207
    ry_2_2    cone_dt_1_2_2_11_4  -0.12236830520629939
    ry_2_2    cone_dt_1_2_2_11_5  0.9375
    ry_2_2    los_dt_0_2_0_1_7_1  0.031249999999999983
    ry_2_2    los_dt_0_2_0_1_8_1  0.0541265877365274
    ry_2_2    los_0_2_0_2_7_1  0.4999999999999997
    ry_2_2    los_dt_0_2_0_2_7_1  0.4687499999999997
    ry_2_2    los_0_2_0_2_8_1  0.8660254037844384
    ry_2_2    los_dt_0_2_0_2_8_1  0.811898816047911
    ry_2_2    los_dt_1_2_0_1_1_1  -0.031249999999999997
    ry_2_2    los_dt_1_2_0_1_2_1  -0.05412658773652741
    ry_2_2    los_dt_1_2_0_1_4_1  -0.05412658773652742
    ry_2_2    los_dt_1_2_0_1_5_1  -0.031249999999999997
    ry_2_2    los_dt_1_2_0_1_7_1  0.031249999999999983
    ry_2_2    los_dt_1_2_0_1_8_1  0.0541265877365274
    ry_2_2    los_dt_1_2_0_1_9_1  0.0625
    ry_2_2    los_dt_1_2_0_1_10_1  0.05412658773652741
    ry_2_2    los_dt_1_2_0_1_11_1  0.03125000000000003
    ry_2_2    los_1_2_0_2_1_1  -0.49999999999999994
    ry_2_2    los_dt_1_2_0_2_1_1  -0.46874999999999994
    ry_2_2    los_1_2_0_2_2_1  -0.8660254037844386
    ry_2_2    los_dt_1_2_0_2_2_1  -0.8118988160479111
    ry_2_2    los_1_2_0_2_4_1  -0.8660254037844387
    ry_2_2    los_dt_1_2_0_2_4_1  -0.8118988160479113
    ry_2_2    los_1_2_0_2_5_1  -0.49999999999999994
    ry_2_2    los_dt_1_2_0_2_5_1  -0.46874999999999994
    ry_2_2    los_1_2_0_2_7_1  0.4999999999999997
    ry_2_2    los_dt_1_2_0_2_7_1  0.4687499999999997
    ry_2_2    los_1_2_0_2_8_1  0.8660254037844384
    ry_2_2    los_dt_1_2_0_2_8_1  0.811898816047911
    ry_2_2    los_1_2_0_2_9_1  1
    ry_2_2    los_dt_1_2_0_2_9_1  0.9375
    ry_2_2    los_1_2_0_2_10_1  0.8660254037844386
    ry_2_2    los_dt_1_2_0_2_10_1  0.8118988160479111
    ry_2_2    los_1_2_0_2_11_1  0.5000000000000004
    ry_2_2    los_dt_1_2_0_2_11_1  0.46875000000000044
    ry_2_2    los_dt_0_2_1_1_1_1  -0.031249999999999997
    ry_2_2    los_dt_0_2_1_1_2_1  -0.05412658773652741
    ry_2_2    los_dt_0_2_1_1_3_1  -0.0625
    ry_2_2    los_dt_0_2_1_1_4_1  -0.05412658773652742
    ry_2_2    los_dt_0_2_1_1_11_1  0.03125000000000003
    ry_2_2    los_0_2_1_2_1_1  -0.49999999999999994
    ry_2_2    los_dt_0_2_1_2_1_1  -0.46874999999999994
    ry_2_2    los_0_2_1_2_2_1  -0.8660254037844386
    ry_2_2    los_dt_0_2_1_2_2_1  -0.8118988160479111
    ry_2_2    los_0_2_1_2_3_1  -1
    ry_2_2    los_dt_0_2_1_2_3_1  -0.9375
    ry_2_2    los_0_2_1_2_4_1  -0.8660254037844387
    ry_2_2    los_dt_0_2_1_2_4_1  -0.8118988160479113
    ry_2_2    los_0_2_1_2_11_1  0.5000000000000004
    ry_2_2    los_dt_0_2_1_2_11_1  0.46875000000000044
    ry_2_2    los_dt_1_2_1_1_1_1  -0.031249999999999997
    ry_2_2    los_dt_1_2_1_1_2_1  -0.05412658773652741
    ry_2_2    los_dt_1_2_1_1_3_1  -0.0625
    ry_2_2    los_dt_1_2_1_1_4_1  -0.05412658773652742
    ry_2_2    los_dt_1_2_1_1_5_1  -0.031249999999999997
    ry_2_2    los_dt_1_2_1_1_7_1  0.031249999999999983
    ry_2_2    los_dt_1_2_1_1_8_1  0.0541265877365274
    ry_2_2    los_dt_1_2_1_1_9_1  0.0625
    ry_2_2    los_dt_1_2_1_1_10_1  0.05412658773652741
    ry_2_2    los_dt_1_2_1_1_11_1  0.03125000000000003
    ry_2_2    los_1_2_1_2_1_1  -0.49999999999999994
    ry_2_2    los_dt_1_2_1_2_1_1  -0.46874999999999994
    ry_2_2    los_1_2_1_2_2_1  -0.8660254037844386
    ry_2_2    los_dt_1_2_1_2_2_1  -0.8118988160479111
    ry_2_2    los_1_2_1_2_3_1  -1
    ry_2_2    los_dt_1_2_1_2_3_1  -0.9375
    ry_2_2    los_1_2_1_2_4_1  -0.8660254037844387
    ry_2_2    los_dt_1_2_1_2_4_1  -0.8118988160479113
    ry_2_2    los_1_2_1_2_5_1  -0.49999999999999994
    ry_2_2    los_dt_1_2_1_2_5_1  -0.46874999999999994
    ry_2_2    los_1_2_1_2_7_1  0.4999999999999997
    ry_2_2    los_dt_1_2_1_2_7_1  0.4687499999999997
    ry_2_2    los_1_2_1_2_8_1  0.8660254037844384
    ry_2_2    los_dt_1_2_1_2_8_1  0.811898816047911
    ry_2_2    los_1_2_1_2_9_1  1
    ry_2_2    los_dt_1_2_1_2_9_1  0.9375
    ry_2_2    los_1_2_1_2_10_1  0.8660254037844386
    ry_2_2    los_dt_1_2_1_2_10_1  0.8118988160479111
    ry_2_2    los_1_2_1_2_11_1  0.5000000000000004
    ry_2_2    los_dt_1_2_1_2_11_1  0.46875000000000044
    ry_2_2    los_dt_0_2_2_1_1_1  -0.031249999999999997
    ry_2_2    los_dt_0_2_2_1_2_1  -0.05412658773652741
    ry_2_2    los_dt_0_2_2_1_9_1  0.0625
    ry_2_2    los_dt_0_2_2_1_10_1  0.05412658773652741
    ry_2_2    los_dt_0_2_2_1_11_1  0.03125000000000003
    ry_2_2    los_dt_0_2_2_1_13_1  0.01293491194027446
    ry_2_2    los_0_2_2_2_1_1  -0.49999999999999994
    ry_2_2    los_dt_0_2_2_2_1_1  -0.46874999999999994
    ry_2_2    los_0_2_2_2_2_1  -0.8660254037844386
    ry_2_2    los_dt_0_2_2_2_2_1  -0.8118988160479111
    ry_2_2    los_0_2_2_2_9_1  1
    ry_2_2    los_dt_0_2_2_2_9_1  0.9375
    ry_2_2    los_0_2_2_2_10_1  0.8660254037844386
    ry_2_2    los_dt_0_2_2_2_10_1  0.8118988160479111
    ry_2_2    los_0_2_2_2_11_1  0.5000000000000004
    ry_2_2    los_dt_0_2_2_2_11_1  0.46875000000000044
    ry_2_2    los_0_2_2_2_13_1  0.20695859104439135
    ry_2_2    los_dt_0_2_2_2_13_1  0.1940236791041169
    ry_2_2    los_dt_1_2_2_1_1_1  -0.031249999999999997
    ry_2_2    los_dt_1_2_2_1_2_1  -0.05412658773652741
    ry_2_2    los_dt_1_2_2_1_5_1  -0.031249999999999997
    ry_2_2    los_dt_1_2_2_1_7_1  0.031249999999999983
    ry_2_2    los_dt_1_2_2_1_8_1  0.0541265877365274
    ry_2_2    los_dt_1_2_2_1_9_1  0.0625
    ry_2_2    los_dt_1_2_2_1_10_1  0.05412658773652741
    ry_2_2    los_dt_1_2_2_1_11_1  0.03125000000000003
    ry_2_2    los_dt_1_2_2_1_12_1  0.06174497039926414
    ry_2_2    los_dt_1_2_2_1_13_1  0.01293491194027446
    ry_2_2    los_dt_1_2_2_1_14_1  -0.06048890667426699
    ry_2_2    los_dt_1_2_2_1_15_1  -0.012875655065615112
    ry_2_2    los_1_2_2_2_1_1  -0.49999999999999994
    ry_2_2    los_dt_1_2_2_2_1_1  -0.46874999999999994
    ry_2_2    los_1_2_2_2_2_1  -0.8660254037844386
    ry_2_2    los_dt_1_2_2_2_2_1  -0.8118988160479111
    ry_2_2    los_1_2_2_2_5_1  -0.49999999999999994
    ry_2_2    los_dt_1_2_2_2_5_1  -0.46874999999999994
    ry_2_2    los_1_2_2_2_7_1  0.4999999999999997
    ry_2_2    los_dt_1_2_2_2_7_1  0.4687499999999997
    ry_2_2    los_1_2_2_2_8_1  0.8660254037844384
    ry_2_2    los_dt_1_2_2_2_8_1  0.811898816047911
    ry_2_2    los_1_2_2_2_9_1  1
    ry_2_2    los_dt_1_2_2_2_9_1  0.9375
    ry_2_2    los_1_2_2_2_10_1  0.8660254037844386
    ry_2_2    los_dt_1_2_2_2_10_1  0.8118988160479111
    ry_2_2    los_1_2_2_2_11_1  0.5000000000000004
    ry_2_2    los_dt_1_2_2_2_11_1  0.46875000000000044
    ry_2_2    los_1_2_2_2_12_1  0.9879195263882262
    ry_2_2    los_dt_1_2_2_2_12_1  0.926174555988962
    ry_2_2    los_1_2_2_2_13_1  0.20695859104439135
    ry_2_2    los_dt_1_2_2_2_13_1  0.1940236791041169
    ry_2_2    los_1_2_2_2_14_1  -0.9678225067882719
    ry_2_2    los_dt_1_2_2_2_14_1  -0.9073336001140049
    ry_2_2    los_1_2_2_2_15_1  -0.2060104810498418
    ry_2_2    los_dt_1_2_2_2_15_1  -0.19313482598422668
    ry_2_2    seg_2_0_1_0_1  1
    ry_2_2    seg_2_0_2_0_0  1
    ry_2_2    seg_2_1_1_0_1  1
    ry_2_2    seg_2_1_1_2_1  -1
    ry_2_2    seg_2_1_2_0_0  1
    ry_2_2    seg_2_1_2_2_0  -1
    ry_2_2    seg_2_2_1_0_1  0.9879195263882262
    ry_2_2    seg_2_2_1_1_1  1
    ry_2_2    seg_2_2_1_2_1  0.20695859104439118
    ry_2_2    seg_2_2_1_4_1  -0.9678225067882719
    ry_2_2    seg_2_2_2_0_0  0.9879195263882262
    ry_2_2    seg_2_2_2_1_0  1
    ry_2_2    seg_2_2_2_2_0  0.20695859104439118
    ry_2_2    seg_2_2_2_4_0  -0.9678225067882719
    ry_2_2    sweep_0_2_1_yp_2  1
    ry_2_2    sweep_0_2_1_yn_2  -1
    ry_2_2    sweep_1_2_1_yp_2  1
    ry_2_2    sweep_1_2_1_yn_2  -1
    ry_2_2    sweep_0_2_2_yp_0  1
    ry_2_2    sweep_0_2_2_yp_1  1
    ry_2_2    sweep_0_2_2_yn_0  -1
    ry_2_2    sweep_0_2_2_yn_1  -1
    ry_2_2    sweep_1_2_2_yp_0  1
    ry_2_2    sweep_1_2_2_yp_1  1
    ry_2_2    sweep_1_2_2_yn_0  -1
    ry_2_2    sweep_1_2_2_yn_1  -1
    ry_2_2    target_0_2_0  -1
    ry_2_2    target_0_2_2  1
    ry_2_2    target_1_2_0  -1
    ry_2_2    target_1_2_2  1
    xi_2_2    speed_update_2_1  1
    xi_2_2    sigma_def_2_2  -4
    xi_2_2    speed_update_2_2  -1
    xi_2_2    lead_x_up_2_2_0  -2
    xi_2_2    lead_x_lo_2_2_0  2
    xi_2_2    lead_x_up_2_2_1  -1.7320508075688774
    xi_2_2    lead_x_lo_2_2_1  1.7320508075688774
    xi_2_2    lead_y_up_2_2_1  -0.9999999999999999
    xi_2_2    lead_y_lo_2_2_1  0.9999999999999999
    xi_2_2    lead_x_up_2_2_2  -1.0000000000000002
    xi_2_2    lead_x_lo_2_2_2  1.0000000000000002
    xi_2_2    lead_y_up_2_2_2  -1.7320508075688772
    xi_2_2    lead_y_lo_2_2_2  1.7320508075688772
    xi_2_2    lead_y_up_2_2_3  -2
    xi_2_2    lead_y_lo_2_2_3  2
    xi_2_2    lead_x_up_2_2_4  0.9999999999999996
    xi_2_2    lead_x_lo_2_2_4  -0.9999999999999996
    xi_2_2    lead_y_up_2_2_4  -1.7320508075688774
    xi_2_2    lead_y_lo_2_2_4  1.7320508075688774
    xi_2_2    lead_x_up_2_2_5  1.7320508075688774
    xi_2_2    lead_x_lo_2_2_5  -1.7320508075688774
    xi_2_2    lead_y_up_2_2_5  -0.9999999999999999
    xi_2_2    lead_y_lo_2_2_5  0.9999999999999999
    xi_2_2    lead_x_up_2_2_6  2
    xi_2_2    lead_x_lo_2_2_6  -2
    xi_2_2    lead_x_up_2_2_7  1.7320508075688776
    xi_2_2    lead_x_lo_2_2_7  -1.7320508075688776
    xi_2_2    lead_y_up_2_2_7  0.9999999999999994
    xi_2_2    lead_y_lo_2_2_7  -0.9999999999999994
    xi_2_2    lead_x_up_2_2_8  1.0000000000000009
    xi_2_2    lead_x_lo_2_2_8  -1.0000000000000009
    xi_2_2    lead_y_up_2_2_8  1.7320508075688767
    xi_2_2    lead_y_lo_2_2_8  -1.7320508075688767
    xi_2_2    lead_y_up_2_2_9  2
    xi_2_2    lead_y_lo_2_2_9  -2
    xi_2_2    lead_x_up_2_2_10  -1.0000000000000002
    xi_2_2    lead_x_lo_2_2_10  1.0000000000000002
    xi_2_2    lead_y_up_2_2_10  1.7320508075688772
    xi_2_2    lead_y_lo_2_2_10  -1.7320508075688772
    xi_2_2    lead_x_up_2_2_11  -1.7320508075688767
    xi_2_2    lead_x_lo_2_2_11  1.7320508075688767
    xi_2_2    lead_y_up_2_2_11  1.0000000000000009
    xi_2_2    lead_y_lo_2_2_11  -1.0000000000000009
    rx_2_3    dx_def_2_2  -1
    rx_2_3    cone_0_2_3_0_0  -0.4999999999999998
    rx_2_3    cone_0_2_3_0_1  0.9238795325112872
    rx_2_3    cone_0_2_3_0_5  -0.4999999999999998
    rx_2_3    cone_0_2_3_1_5  -0.8660254037844385
    rx_2_3    cone_0_2_3_2_0  0.4999999999999999
    rx_2_3    cone_0_2_3_2_5  -1
    rx_2_3    cone_0_2_3_3_0  0.8660254037844387
    rx_2_3    cone_0_2_3_3_5  -0.8660254037844385
    rx_2_3    cone_0_2_3_4_0  1
    rx_2_3    cone_0_2_3_4_5  -0.5000000000000003
    rx_2_3    cone_0_2_3_5_0  0.8660254037844384
    rx_2_3    cone_0_2_3_5_3  -0.9238795325112863
    rx_2_3    cone_0_2_3_5_4  -0.9914448613738107
    rx_2_3    cone_0_2_3_6_0  0.4999999999999998
    rx_2_3    cone_0_2_3_6_1  -0.9238795325112864
    rx_2_3    cone_0_2_3_6_2  -0.9914448613738106
    rx_2_3    cone_0_2_3_6_3  -0.9914448613738105
    rx_2_3    cone_0_2_3_6_4  -0.9238795325112864
    rx_2_3    cone_0_2_3_6_5  0.5000000000000002
    rx_2_3    cone_0_2_3_7_1  -0.9914448613738103
    rx_2_3    cone_0_2_3_7_2  -0.9238795325112867
    rx_2_3    cone_0_2_3_7_3  -0.793353340291236
    rx_2_3    cone_0_2_3_7_4  -0.6087614290087191
    rx_2_3    cone_0_2_3_7_5  0.8660254037844384
    rx_2_3    cone_0_2_3_8_0  -0.4999999999999998
    rx_2_3    cone_0_2_3_8_1  -0.793353340291236
    rx_2_3    cone_0_2_3_8_2  -0.6087614290087194
    rx_2_3    cone_0_2_3_8_3  -0.3826834323650912
    rx_2_3    cone_0_2_3_8_4  -0.13052619222005
    rx_2_3    cone_0_2_3_8_5  1
    rx_2_3    cone_0_2_3_9_0  -0.8660254037844384
    rx_2_3    cone_0_2_3_9_1  -0.3826834323650911
    rx_2_3    cone_0_2_3_9_2  -0.13052619222005146
    rx_2_3    cone_0_2_3_9_3  0.13052619222005224
    rx_2_3    cone_0_2_3_9_4  0.38268343236508773
    rx_2_3    cone_0_2_3_9_5  0.8660254037844389
    rx_2_3    cone_0_2_3_10_0  -1
    rx_2_3    cone_0_2_3_10_1  0.13052619222005038
    rx_2_3    cone_0_2_3_10_2  0.3826834323650908
    rx_2_3    cone_0_2_3_10_3  0.6087614290087194
    rx_2_3    cone_0_2_3_10_4  0.7933533402912352
    rx_2_3    cone_0_2_3_10_5  0.5000000000000006
    rx_2_3    cone_0_2_3_11_0  -0.8660254037844389
    rx_2_3    cone_0_2_3_11_1  0.6087614290087217
    rx_2_3    cone_0_2_3_11_2  0.7933533402912338
    rx_2_3    cone_0_2_3_11_3  0.9238795325112863
    rx_2_3    cone_1_2_3_0_0  -0.4999999999999998
    rx_2_3    cone_1_2_3_0_1  0.9238795325112872
    rx_2_3    cone_1_2_3_0_2  0.9914448613738103
    rx_2_3    cone_1_2_3_0_3  0.9914448613738105
    rx_2_3    cone_1_2_3_0_4  0.9238795325112862
    rx_2_3    cone_1_2_3_0_5  -0.4999999999999998
    rx_2_3    cone_1_2_3_1_1  0.9914448613738104
    rx_2_3    cone_1_2_3_1_2  0.9238795325112868
    rx_2_3    cone_1_2_3_1_3  0.7933533402912355
    rx_2_3    cone_1_2_3_1_4  0.60876142900872
    rx_2_3    cone_1_2_3_1_5  -0.8660254037844385
    rx_2_3    cone_1_2_3_2_0  0.4999999999999999
    rx_2_3    cone_1_2_3_2_1  0.7933533402912355
    rx_2_3    cone_1_2_3_2_2  0.6087614290087204
    rx_2_3    cone_1_2_3_2_3  0.38268343236509
    rx_2_3    cone_1_2_3_2_4  0.13052619222005055
    rx_2_3    cone_1_2_3_2_5  -1
    rx_2_3    cone_1_2_3_3_0  0.8660254037844387
    rx_2_3    cone_1_2_3_3_1  0.3826834323650899
    rx_2_3    cone_1_2_3_3_2  0.13052619222005074
    rx_2_3    cone_1_2_3_3_3  -0.1305261922200512
    rx_2_3    cone_1_2_3_3_4  -0.3826834323650898
    rx_2_3    cone_1_2_3_3_5  -0.8660254037844385
    rx_2_3    cone_1_2_3_4_0  1
    rx_2_3    cone_1_2_3_4_1  -0.13052619222005235
    rx_2_3    cone_1_2_3_4_2  -0.3826834323650897
    rx_2_3    cone_1_2_3_4_3  -0.6087614290087208
    rx_2_3    cone_1_2_3_4_4  -0.793353340291235
    rx_2_3    cone_1_2_3_4_5  -0.5000000000000003
    rx_2_3    cone_1_2_3_5_0  0.8660254037844384
    rx_2_3    cone_1_2_3_5_1  -0.6087614290087211
    rx_2_3    cone_1_2_3_5_2  -0.7933533402912353
    rx_2_3    cone_1_2_3_5_3  -0.9238795325112863
    rx_2_3    cone_1_2_3_5_4  -0.9914448613738107
    rx_2_3    cone_1_2_3_6_0  0.4999999999999998
    rx_2_3    cone_1_2_3_6_1  -0.9238795325112864
    rx_2_3    cone_1_2_3_6_2  -0.9914448613738106
    rx_2_3    cone_1_2_3_6_3  -0.9914448613738105
    rx_2_3    cone_1_2_3_6_4  -0.9238795325112864
    rx_2_3    cone_1_2_3_6_5  0.5000000000000002
    rx_2_3    cone_1_2_3_7_1  -0.9914448613738103
    rx_2_3    cone_1_2_3_7_2  -0.9238795325112867
    rx_2_3    cone_1_2_3_7_3  -0.793353340291236
    rx_2_3    cone_1_2_3_7_4  -0.6087614290087191
    rx_2_3    cone_1_2_3_7_5  0.8660254037844384
    rx_2_3    cone_1_2_3_8_0  -0.4999999999999998
    rx_2_3    cone_1_2_3_8_1  -0.793353340291236
    rx_2_3    cone_1_2_3_8_2  -0.6087614290087194
    rx_2_3    cone_1_2_3_8_3  -0.3826834323650912
    rx_2_3    cone_1_2_3_8_4  -0.13052619222005
    rx_2_3    cone_1_2_3_8_5  1
    rx_2_3    cone_1_2_3_9_0  -0.8660254037844384
    rx_2_3    cone_1_2_3_9_1  -0.3826834323650911
    rx_2_3    cone_1_2_3_9_2  -0.13052619222005146
    rx_2_3    cone_1_2_3_9_3  0.13052619222005224
    rx_2_3    cone_1_2_3_9_4  0.38268343236508773
    rx_2_3    cone_1_2_3_9_5  0.8660254037844389
    rx_2_3    cone_1_2_3_10_0  -1
    rx_2_3    cone_1_2_3_10_1  0.13052619222005038
    rx_2_3    cone_1_2_3_10_2  0.3826834323650908
    rx_2_3    cone_1_2_3_10_3  0.6087614290087194
    rx_2_3    cone_1_2_3_10_4  0.7933533402912352
    rx_2_3    cone_1_2_3_10_5  0.5000000000000006
    rx_2_3    cone_1_2_3_11_0  -0.8660254037844389
    rx_2_3    cone_1_2_3_11_1  0.6087614290087217
    rx_2_3    cone_1_2_3_11_2  0.7933533402912338
    rx_2_3    cone_1_2_3_11_3  0.9238795325112863
    rx_2_3    cone_1_2_3_11_4  0.9914448613738105
    rx_2_3    cone_dt_1_2_2_0_0  -0.031249999999999997
    rx_2_3    cone_dt_1_2_2_0_1  0.05774247078195543
    rx_2_3    cone_dt_1_2_2_0_2  0.06196530383586315
    rx_2_3    cone_dt_1_2_2_0_3  0.06196530383586316
    rx_2_3    cone_dt_1_2_2_0_4  0.05774247078195542
    rx_2_3    cone_dt_1_2_2_0_5  -0.031249999999999997
    rx_2_3    cone_dt_1_2_2_1_1  0.06196530383586315
    rx_2_3    cone_dt_1_2_2_1_2  0.05774247078195543
    rx_2_3    cone_dt_1_2_2_1_3  0.0495845837682022
    rx_2_3    cone_dt_1_2_2_1_4  0.03804758931304505
    rx_2_3    cone_dt_1_2_2_1_5  -0.05412658773652741
    rx_2_3    cone_dt_1_2_2_2_0  0.031249999999999997
    rx_2_3    cone_dt_1_2_2_2_1  0.0495845837682022
    rx_2_3    cone_dt_1_2_2_2_2  0.03804758931304505
    rx_2_3    cone_dt_1_2_2_2_3  0.023917714522818115
    rx_2_3    cone_dt_1_2_2_2_4  0.008157887013753242
    rx_2_3    cone_dt_1_2_2_2_5  -0.0625
    rx_2_3    cone_dt_1_2_2_3_0  0.05412658773652742
    rx_2_3    cone_dt_1_2_2_3_1  0.02391771452281811
    rx_2_3    cone_dt_1_2_2_3_2  0.008157887013753211
    rx_2_3    cone_dt_1_2_2_3_3  -0.008157887013753203
    rx_2_3    cone_dt_1_2_2_3_4  -0.023917714522818156
    rx_2_3    cone_dt_1_2_2_3_5  -0.0541265877365274
    rx_2_3    cone_dt_1_2_2_4_0  0.0625
    rx_2_3    cone_dt_1_2_2_4_1  -0.00815788701375321
    rx_2_3    cone_dt_1_2_2_4_2  -0.023917714522818115
    rx_2_3    cone_dt_1_2_2_4_3  -0.03804758931304503
    rx_2_3    cone_dt_1_2_2_4_4  -0.04958458376820219
    rx_2_3    cone_dt_1_2_2_4_5  -0.03125000000000002
    rx_2_3    cone_dt_1_2_2_5_0  0.0541265877365274
    rx_2_3    cone_dt_1_2_2_5_1  -0.038047589313045055
    rx_2_3    cone_dt_1_2_2_5_2  -0.04958458376820219
    rx_2_3    cone_dt_1_2_2_5_3  -0.05774247078195543
    rx_2_3    cone_dt_1_2_2_5_4  -0.06196530383586316
    rx_2_3    cone_dt_1_2_2_6_0  0.031249999999999997
    rx_2_3    cone_dt_1_2_2_6_1  -0.05774247078195543
    rx_2_3    cone_dt_1_2_2_6_2  -0.06196530383586316
    rx_2_3    cone_dt_1_2_2_6_3  -0.06196530383586315
    rx_2_3    cone_dt_1_2_2_6_4  -0.05774247078195542
    rx_2_3    cone_dt_1_2_2_6_5  0.03125000000000001
    rx_2_3    cone_dt_1_2_2_7_1  -0.06196530383586315
    rx_2_3    cone_dt_1_2_2_7_2  -0.057742470781955414
    rx_2_3    cone_dt_1_2_2_7_3  -0.049584583768202226
    rx_2_3    cone_dt_1_2_2_7_4  -0.038047589313045055
    rx_2_3    cone_dt_1_2_2_7_5  0.0541265877365274
    rx_2_3    cone_dt_1_2_2_8_0  -0.031249999999999986
    rx_2_3    cone_dt_1_2_2_8_1  -0.049584583768202226
    rx_2_3    cone_dt_1_2_2_8_2  -0.038047589313045055
    rx_2_3    cone_dt_1_2_2_8_3  -0.02391771452281812
    rx_2_3    cone_dt_1_2_2_8_4  -0.00815788701375322
    rx_2_3    cone_dt_1_2_2_8_5  0.0625
    rx_2_3    cone_dt_1_2_2_9_0  -0.0541265877365274
    rx_2_3    cone_dt_1_2_2_9_1  -0.023917714522818125
    rx_2_3    cone_dt_1_2_2_9_2  -0.008157887013753265
    rx_2_3    cone_dt_1_2_2_9_3  0.008157887013753216
    rx_2_3    cone_dt_1_2_2_9_4  0.023917714522818052
    rx_2_3    cone_dt_1_2_2_9_5  0.05412658773652744
    rx_2_3    cone_dt_1_2_2_10_0  -0.0625
    rx_2_3    cone_dt_1_2_2_10_1  0.008157887013753216
    rx_2_3    cone_dt_1_2_2_10_2  0.023917714522818087
    rx_2_3    cone_dt_1_2_2_10_3  0.038047589313045034
    rx_2_3    cone_dt_1_2_2_10_4  0.04958458376820218
    rx_2_3    cone_dt_1_2_2_10_5  0.03125000000000003
    rx_2_3    cone_dt_1_2_2_11_0  -0.05412658773652744
    rx_2_3    cone_dt_1_2_2_11_1  0.03804758931304499
    rx_2_3    cone_dt_1_2_2_11_2  0.04958458376820216
    rx_2_3    cone_dt_1_2_2_11_3  0.05774247078195542
    rx_2_3    cone_dt_1_2_2_11_4  0.06196530383586314
    rx_2_3    los_dt_0_2_0_2_6_1  0.0625
    rx_2_3    los_dt_0_2_0_2_7_1  0.054126587736527426
    rx_2_3    los_dt_0_2_0_2_8_1  0.03125000000000003
    rx_2_3    los_0_2_0_3_6_1  1
    rx_2_3    los_0_2_0_3_7_1  0.8660254037844388
    rx_2_3    los_0_2_0_3_8_1  0.5000000000000004
    rx_2_3    los_dt_1_2_0_2_0_1  -0.0625
    rx_2_3    los_dt_1_2_0_2_1_1  -0.05412658773652742
    rx_2_3    los_dt_1_2_0_2_2_1  -0.03125000000000001
    rx_2_3    los_dt_1_2_0_2_4_1  0.031249999999999986
    rx_2_3    los_dt_1_2_0_2_5_1  0.05412658773652742
    rx_2_3    los_dt_1_2_0_2_6_1  0.0625
    rx_2_3    los_dt_1_2_0_2_7_1  0.054126587736527426
    rx_2_3    los_dt_1_2_0_2_8_1  0.03125000000000003
    rx_2_3    los_dt_1_2_0_2_10_1  -0.03125000000000001
    rx_2_3    los_dt_1_2_0_2_11_1  -0.0541265877365274
    rx_2_3    los_1_2_0_3_0_1  -1
    rx_2_3    los_1_2_0_3_1_1  -0.8660254037844387
    rx_2_3    los_1_2_0_3_2_1  -0.5000000000000001
    rx_2_3    los_1_2_0_3_4_1  0.4999999999999998
    rx_2_3    los_1_2_0_3_5_1  0.8660254037844387
    rx_2_3    los_1_2_0_3_6_1  1
    rx_2_3    los_1_2_0_3_7_1  0.8660254037844388
    rx_2_3    los_1_2_0_3_8_1  0.5000000000000004
    rx_2_3    los_1_2_0_3_10_1  -0.5000000000000001
    rx_2_3    los_1_2_0_3_11_1  -0.8660254037844384
    rx_2_3    los_dt_0_2_1_2_0_1  -0.0625
    rx_2_3    los_dt_0_2_1_2_1_1  -0.05412658773652742
    rx_2_3    los_dt_0_2_1_2_2_1  -0.03125000000000001
    rx_2_3    los_dt_0_2_1_2_4_1  0.031249999999999986
    rx_2_3    los_dt_0_2_1_2_11_1  -0.0541265877365274
    rx_2_3    los_0_2_1_3_0_1  -1
    rx_2_3    los_0_2_1_3_1_1  -0.8660254037844387
    rx_2_3    los_0_2_1_3_2_1  -0.5000000000000001
    rx_2_3    los_0_2_1_3_4_1  0.4999999999999998
    rx_2_3    los_0_2_1_3_11_1  -0.8660254037844384
    rx_2_3    los_dt_1_2_1_2_0_1  -0.0625
    rx_2_3    los_dt_1_2_1_2_1_1  -0.05412658773652742
    rx_2_3    los_dt_1_2_1_2_2_1  -0.03125000000000001
    rx_2_3    los_dt_1_2_1_2_4_1  0.031249999999999986
    rx_2_3    los_dt_1_2_1_2_5_1  0.05412658773652742
    rx_2_3    los_dt_1_2_1_2_6_1  0.0625
    rx_2_3    los_dt_1_2_1_2_7_1  0.054126587736527426
    rx_2_3    los_dt_1_2_1_2_8_1  0.03125000000000003
    rx_2_3    los_dt_1_2_1_2_10_1  -0.03125000000000001
    rx_2_3    los_dt_1_2_1_2_11_1  -0.0541265877365274
    rx_2_3    los_1_2_1_3_0_1  -1
    rx_2_3    los_1_2_1_3_1_1  -0.8660254037844387
    rx_2_3    los_1_2_1_3_2_1  -0.5000000000000001
    rx_2_3    los_1_2_1_3_4_1  0.4999999999999998
    rx_2_3    los_1_2_1_3_5_1  0.8660254037844387
    rx_2_3    los_1_2_1_3_6_1  1
    rx_2_3    los_1_2_1_3_7_1  0.8660254037844388
    rx_2_3    los_1_2_1_3_8_1  0.5000000000000004
    rx_2_3    los_1_2_1_3_10_1  -0.5000000000000001
    rx_2_3    los_1_2_1_3_11_1  -0.8660254037844384
    rx_2_3    los_dt_0_2_2_2_0_1  -0.0625
    rx_2_3    los_dt_0_2_2_2_1_1  -0.05412658773652742
    rx_2_3    los_dt_0_2_2_2_2_1  -0.03125000000000001
    rx_2_3    los_dt_0_2_2_2_10_1  -0.03125000000000001
    rx_2_3    los_dt_0_2_2_2_11_1  -0.0541265877365274
    rx_2_3    los_dt_0_2_2_2_13_1  -0.06114685644493382
    rx_2_3    los_0_2_2_3_0_1  -1
    rx_2_3    los_0_2_2_3_1_1  -0.8660254037844387
    rx_2_3    los_0_2_2_3_2_1  -0.5000000000000001
    rx_2_3    los_0_2_2_3_10_1  -0.5000000000000001
    rx_2_3    los_0_2_2_3_11_1  -0.8660254037844384
    rx_2_3    los_0_2_2_3_13_1  -0.9783497031189411
    rx_2_3    los_dt_1_2_2_2_0_1  -0.0625
    rx_2_3    los_dt_1_2_2_2_1_1  -0.05412658773652742
    rx_2_3    los_dt_1_2_2_2_2_1  -0.03125000000000001
    rx_2_3    los_dt_1_2_2_2_5_1  0.05412658773652742
    rx_2_3    los_dt_1_2_2_2_6_1  0.0625
    rx_2_3    los_dt_1_2_2_2_7_1  0.054126587736527426
    rx_2_3    los_dt_1_2_2_2_8_1  0.03125000000000003
    rx_2_3    los_dt_1_2_2_2_10_1  -0.03125000000000001
    rx_2_3    los_dt_1_2_2_2_11_1  -0.0541265877365274
    rx_2_3    los_dt_1_2_2_2_12_1  0.009685485552825756
    rx_2_3    los_dt_1_2_2_2_13_1  -0.06114685644493382
    rx_2_3    los_dt_1_2_2_2_14_1  -0.01572711573530946
    rx_2_3    los_dt_1_2_2_2_15_1  0.061159361561671816
    rx_2_3    los_1_2_2_3_0_1  -1
    rx_2_3    los_1_2_2_3_1_1  -0.8660254037844387
    rx_2_3    los_1_2_2_3_2_1  -0.5000000000000001
    rx_2_3    los_1_2_2_3_5_1  0.8660254037844387
    rx_2_3    los_1_2_2_3_6_1  1
    rx_2_3    los_1_2_2_3_7_1  0.8660254037844388
    rx_2_3    los_1_2_2_3_8_1  0.5000000000000004
    rx_2_3    los_1_2_2_3_10_1  -0.5000000000000001
    rx_2_3    los_1_2_2_3_11_1  -0.8660254037844384
    rx_2_3    los_1_2_2_3_12_1  0.1549677688452121
    rx_2_3    los_1_2_2_3_13_1  -0.9783497031189411
    rx_2_3    los_1_2_2_3_14_1  -0.25163385176495134
    rx_2_3    los_1_2_2_3_15_1  0.978549784986749
    rx_2_3    seg_2_0_2_1_1  -1
    rx_2_3    seg_2_0_2_3_1  1
    rx_2_3    seg_2_1_2_1_1  -1
    rx_2_3    seg_2_1_2_3_1  1
    rx_2_3    seg_2_2_2_0_1  0.1549677688452121
    rx_2_3    seg_2_2_2_2_1  -0.9783497031189413
    rx_2_3    seg_2_2_2_3_1  -1
    rx_2_3    seg_2_2_2_4_1  -0.25163385176495134
    rx_2_3    sweep_0_2_2_xp_2  1
    rx_2_3    sweep_0_2_2_xn_2  -1
    rx_2_3    sweep_1_2_2_xp_2  1
    rx_2_3    sweep_1_2_2_xn_2  -1
    rx_2_3    target_0_3_1  1
    rx_2_3    target_0_3_3  -1
    rx_2_3    target_1_3_1  1
    rx_2_3    target_1_3_3  -1
    rx_2_3    wcost_0_0_0  1.1363636363636365
    rx_2_3    wcost_0_0_1  1.0498631051264622
    rx_2_3    wcost_0_0_2  0.8035304331665313
    rx_2_3    wcost_0_0_3  0.4348675367785112
    rx_2_3    wcost_0_0_5  -0.43486753677851103
    rx_2_3    wcost_0_0_6  -0.8035304331665312
    rx_2_3    wcost_0_0_7  -1.0498631051264622
    rx_2_3    wcost_0_0_8  -1.1363636363636365
    rx_2_3    wcost_0_0_9  -1.0498631051264624
    rx_2_3    wcost_0_0_10  -0.8035304331665315
    rx_2_3    wcost_0_0_11  -0.43486753677851175
    rx_2_3    wcost_0_0_13  0.43486753677851137
    rx_2_3    wcost_0_0_14  0.803530433166531
    rx_2_3    wcost_0_0_15  1.049863105126462
    rx_2_3    wcost_1_0_0  1.1363636363636365
    rx_2_3    wcost_1_0_1  1.0498631051264622
    rx_2_3    wcost_1_0_2  0.8035304331665313
    rx_2_3    wcost_1_0_3  0.4348675367785112
    rx_2_3    wcost_1_0_5  -0.43486753677851103
    rx_2_3    wcost_1_0_6  -0.8035304331665312
    rx_2_3    wcost_1_0_7  -1.0498631051264622
    rx_2_3    wcost_1_0_8  -1.1363636363636365
    rx_2_3    wcost_1_0_9  -1.0498631051264624
    rx_2_3    wcost_1_0_10  -0.8035304331665315
    rx_2_3    wcost_1_0_11  -0.43486753677851175
    rx_2_3    wcost_1_0_13  0.43486753677851137
    rx_2_3    wcost_1_0_14  0.803530433166531
    rx_2_3    wcost_1_0_15  1.049863105126462
    ry_2_3    dy_def_2_2  -1
    ry_2_3    cone_0_2_3_0_0  -0.8660254037844387
    ry_2_3    cone_0_2_3_0_1  -0.38268343236508895
    ry_2_3    cone_0_2_3_0_5  0.8660254037844387
    ry_2_3    cone_0_2_3_1_0  -1
    ry_2_3    cone_0_2_3_1_5  0.5000000000000001
    ry_2_3    cone_0_2_3_2_0  -0.8660254037844387
    ry_2_3    cone_0_2_3_3_0  -0.4999999999999998
    ry_2_3    cone_0_2_3_3_5  -0.5000000000000003
    ry_2_3    cone_0_2_3_4_5  -0.8660254037844385
    ry_2_3    cone_0_2_3_5_0  0.5000000000000004
    ry_2_3    cone_0_2_3_5_3  0.38268343236509106
    ry_2_3    cone_0_2_3_5_4  0.1305261922200492
    ry_2_3    cone_0_2_3_5_5  -1
    ry_2_3    cone_0_2_3_6_0  0.8660254037844387
    ry_2_3    cone_0_2_3_6_1  0.3826834323650905
    ry_2_3    cone_0_2_3_6_2  0.1305261922200499
    ry_2_3    cone_0_2_3_6_3  -0.13052619222005132
    ry_2_3    cone_0_2_3_6_4  -0.3826834323650906
    ry_2_3    cone_0_2_3_6_5  -0.8660254037844386
    ry_2_3    cone_0_2_3_7_0  1
    ry_2_3    cone_0_2_3_7_1  -0.1305261922200525
    ry_2_3    cone_0_2_3_7_2  -0.3826834323650897
    ry_2_3    cone_0_2_3_7_3  -0.6087614290087194
    ry_2_3    cone_0_2_3_7_4  -0.7933533402912364
    ry_2_3    cone_0_2_3_7_5  -0.5000000000000006
    ry_2_3    cone_0_2_3_8_0  0.8660254037844387
    ry_2_3    cone_0_2_3_8_1  -0.6087614290087197
    ry_2_3    cone_0_2_3_8_2  -0.7933533402912362
    ry_2_3    cone_0_2_3_8_3  -0.9238795325112862
    ry_2_3    cone_0_2_3_8_4  -0.9914448613738106
    ry_2_3    cone_0_2_3_9_0  0.5000000000000006
    ry_2_3    cone_0_2_3_9_1  -0.9238795325112862
    ry_2_3    cone_0_2_3_9_2  -0.9914448613738105
    ry_2_3    cone_0_2_3_9_3  -0.9914448613738105
    ry_2_3    cone_0_2_3_9_4  -0.9238795325112876
    ry_2_3    cone_0_2_3_9_5  0.4999999999999994
    ry_2_3    cone_0_2_3_10_1  -0.9914448613738106
    ry_2_3    cone_0_2_3_10_2  -0.9238795325112864
    ry_2_3    cone_0_2_3_10_3  -0.7933533402912362
    ry_2_3    cone_0_2_3_10_4  -0.6087614290087204
    ry_2_3    cone_0_2_3_10_5  0.8660254037844384
    ry_2_3    cone_0_2_3_11_0  -0.4999999999999994
    ry_2_3    cone_0_2_3_11_1  -0.7933533402912344
    ry_2_3    cone_0_2_3_11_2  -0.6087614290087223
    ry_2_3    cone_0_2_3_11_3  -0.38268343236509084
    ry_2_3    cone_0_2_3_11_5  1
    ry_2_3    cone_1_2_3_0_0  -0.8660254037844387
    ry_2_3    cone_1_2_3_0_1  -0.38268343236508895
    ry_2_3    cone_1_2_3_0_2  -0.13052619222005205
    ry_2_3    cone_1_2_3_0_3  0.13052619222005113
    ry_2_3    cone_1_2_3_0_4  0.382683432365091
    ry_2_3    cone_1_2_3_0_5  0.8660254037844387
    ry_2_3    cone_1_2_3_1_0  -1
    ry_2_3    cone_1_2_3_1_1  0.13052619222005232
    ry_2_3    cone_1_2_3_1_2  0.38268343236508967
    ry_2_3    cone_1_2_3_1_3  0.6087614290087202
    ry_2_3    cone_1_2_3_1_4  0.7933533402912356
    ry_2_3    cone_1_2_3_1_5  0.5000000000000001
    ry_2_3    cone_1_2_3_2_0  -0.8660254037844387
    ry_2_3    cone_1_2_3_2_1  0.6087614290087201
    ry_2_3    cone_1_2_3_2_2  0.7933533402912354
    ry_2_3    cone_1_2_3_2_3  0.9238795325112866
    ry_2_3    cone_1_2_3_2_4  0.9914448613738106
    ry_2_3    cone_1_2_3_3_0  -0.4999999999999998
    ry_2_3    cone_1_2_3_3_1  0.9238795325112867
    ry_2_3    cone_1_2_3_3_2  0.9914448613738105
    ry_2_3    cone_1_2_3_3_3  0.9914448613738105
    ry_2_3    cone_1_2_3_3_4  0.9238795325112867
    ry_2_3    cone_1_2_3_3_5  -0.5000000000000003
    ry_2_3    cone_1_2_3_4_1  0.9914448613738104
    ry_2_3    cone_1_2_3_4_2  0.9238795325112867
    ry_2_3    cone_1_2_3_4_3  0.793353340291235
    ry_2_3    cone_1_2_3_4_4  0.6087614290087209
    ry_2_3    cone_1_2_3_4_5  -0.8660254037844385
    ry_2_3    cone_1_2_3_5_0  0.5000000000000004
    ry_2_3    cone_1_2_3_5_1  0.7933533402912348
    ry_2_3    cone_1_2_3_5_2  0.6087614290087203
    ry_2_3    cone_1_2_3_5_3  0.38268343236509106
    ry_2_3    cone_1_2_3_5_4  0.1305261922200492
    ry_2_3    cone_1_2_3_5_5  -1
    ry_2_3    cone_1_2_3_6_0  0.8660254037844387
    ry_2_3    cone_1_2_3_6_1  0.3826834323650905
    ry_2_3    cone_1_2_3_6_2  0.1305261922200499
    ry_2_3    cone_1_2_3_6_3  -0.13052619222005132
    ry_2_3    cone_1_2_3_6_4  -0.3826834323650906
    ry_2_3    cone_1_2_3_6_5  -0.8660254037844386
    ry_2_3    cone_1_2_3_7_0  1
    ry_2_3    cone_1_2_3_7_1  -0.1305261922200525
    ry_2_3    cone_1_2_3_7_2  -0.3826834323650897
    ry_2_3    cone_1_2_3_7_3  -0.6087614290087194
    ry_2_3    cone_1_2_3_7_4  -0.7933533402912364
    ry_2_3    cone_1_2_3_7_5  -0.5000000000000006
    ry_2_3    cone_1_2_3_8_0  0.8660254037844387
    ry_2_3    cone_1_2_3_8_1  -0.6087614290087197
    ry_2_3    cone_1_2_3_8_2  -0.7933533402912362
    ry_2_3    cone_1_2_3_8_3  -0.9238795325112862
    ry_2_3    cone_1_2_3_8_4  -0.9914448613738106
    ry_2_3    cone_1_2_3_9_0  0.5000000000000006
    ry_2_3    cone_1_2_3_9_1  -0.9238795325112862
    ry_2_3    cone_1_2_3_9_2  -0.9914448613738105
    ry_2_3    cone_1_2_3_9_3  -0.9914448613738105
    ry_2_3    cone_1_2_3_9_4  -0.9238795325112876
    ry_2_3    cone_1_2_3_9_5  0.4999999999999994
    ry_2_3    cone_1_2_3_10_1  -0.9914448613738106
    ry_2_3    cone_1_2_3_10_2  -0.9238795325112864
    ry_2_3    cone_1_2_3_10_3  -0.7933533402912362
    ry_2_3    cone_1_2_3_10_4  -0.6087614290087204
    ry_2_3    cone_1_2_3_10_5  0.8660254037844384
    ry_2_3    cone_1_2_3_11_0  -0.4999999999999994
    ry_2_3    cone_1_2_3_11_1  -0.7933533402912344
    ry_2_3    cone_1_2_3_11_2  -0.6087614290087223
    ry_2_3    cone_1_2_3_11_3  -0.38268343236509084
    ry_2_3    cone_1_2_3_11_4  -0.13052619222005102
    ry_2_3    cone_1_2_3_11_5  1
    ry_2_3    cone_dt_1_2_2_0_0  -0.05412658773652742
    ry_2_3    cone_dt_1_2_2_0_1  -0.02391771452281811
    ry_2_3    cone_dt_1_2_2_0_2  -0.008157887013753208
    ry_2_3    cone_dt_1_2_2_0_3  0.008157887013753208
    ry_2_3    cone_dt_1_2_2_0_4  0.023917714522818115
    ry_2_3    cone_dt_1_2_2_0_5  0.05412658773652742
    ry_2_3    cone_dt_1_2_2_1_0  -0.0625
    ry_2_3    cone_dt_1_2_2_1_1  0.008157887013753208
    ry_2_3    cone_dt_1_2_2_1_2  0.02391771452281811
    ry_2_3    cone_dt_1_2_2_1_3  0.03804758931304505
    ry_2_3    cone_dt_1_2_2_1_4  0.0495845837682022
    ry_2_3    cone_dt_1_2_2_1_5  0.03125000000000001
    ry_2_3    cone_dt_1_2_2_2_0  -0.05412658773652742
    ry_2_3    cone_dt_1_2_2_2_1  0.03804758931304505
    ry_2_3    cone_dt_1_2_2_2_2  0.0495845837682022
    ry_2_3    cone_dt_1_2_2_2_3  0.05774247078195542
    ry_2_3    cone_dt_1_2_2_2_4  0.06196530383586315
    ry_2_3    cone_dt_1_2_2_3_0  -0.031249999999999997
    ry_2_3    cone_dt_1_2_2_3_1  0.05774247078195543
    ry_2_3    cone_dt_1_2_2_3_2  0.06196530383586315
    ry_2_3    cone_dt_1_2_2_3_3  0.06196530383586315
    ry_2_3    cone_dt_1_2_2_3_4  0.0577424707819554
    ry_2_3    cone_dt_1_2_2_3_5  -0.031250000000000014
    ry_2_3    cone_dt_1_2_2_4_1  0.06196530383586315
    ry_2_3    cone_dt_1_2_2_4_2  0.05774247078195542
    ry_2_3    cone_dt_1_2_2_4_3  0.049584583768202205
    ry_2_3    cone_dt_1_2_2_4_4  0.03804758931304504
    ry_2_3    cone_dt_1_2_2_4_5  -0.0541265877365274
    ry_2_3    cone_dt_1_2_2_5_0  0.031250000000000014
    ry_2_3    cone_dt_1_2_2_5_1  0.049584583768202184
    ry_2_3    cone_dt_1_2_2_5_2  0.03804758931304504
    ry_2_3    cone_dt_1_2_2_5_3  0.023917714522818094
    ry_2_3    cone_dt_1_2_2_5_4  0.00815788701375322
    ry_2_3    cone_dt_1_2_2_5_5  -0.0625
    ry_2_3    cone_dt_1_2_2_6_0  0.05412658773652742
    ry_2_3    cone_dt_1_2_2_6_1  0.023917714522818094
    ry_2_3    cone_dt_1_2_2_6_2  0.00815788701375322
    ry_2_3    cone_dt_1_2_2_6_3  -0.008157887013753203
    ry_2_3    cone_dt_1_2_2_6_4  -0.023917714522818136
    ry_2_3    cone_dt_1_2_2_6_5  -0.05412658773652741
    ry_2_3    cone_dt_1_2_2_7_0  0.0625
    ry_2_3    cone_dt_1_2_2_7_1  -0.008157887013753203
    ry_2_3    cone_dt_1_2_2_7_2  -0.023917714522818125
    ry_2_3    cone_dt_1_2_2_7_3  -0.03804758931304501
    ry_2_3    cone_dt_1_2_2_7_4  -0.049584583768202184
    ry_2_3    cone_dt_1_2_2_7_5  -0.03125000000000003
    ry_2_3    cone_dt_1_2_2_8_0  0.05412658773652742
    ry_2_3    cone_dt_1_2_2_8_1  -0.03804758931304501
    ry_2_3    cone_dt_1_2_2_8_2  -0.049584583768202184
    ry_2_3    cone_dt_1_2_2_8_3  -0.05774247078195542
    ry_2_3    cone_dt_1_2_2_8_4  -0.06196530383586316
    ry_2_3    cone_dt_1_2_2_9_0  0.03125000000000003
    ry_2_3    cone_dt_1_2_2_9_1  -0.057742470781955414
    ry_2_3    cone_dt_1_2_2_9_2  -0.06196530383586314
    ry_2_3    cone_dt_1_2_2_9_3  -0.06196530383586315
    ry_2_3    cone_dt_1_2_2_9_4  -0.05774247078195544
    ry_2_3    cone_dt_1_2_2_9_5  0.031249999999999962
    ry_2_3    cone_dt_1_2_2_10_1  -0.06196530383586315
    ry_2_3    cone_dt_1_2_2_10_2  -0.05774247078195543
    ry_2_3    cone_dt_1_2_2_10_3  -0.049584583768202205
    ry_2_3    cone_dt_1_2_2_10_4  -0.03804758931304507
    ry_2_3    cone_dt_1_2_2_10_5  0.0541265877365274
    ry_2_3    cone_dt_1_2_2_11_0  -0.031249999999999962
    ry_2_3    cone_dt_1_2_2_11_1  -0.04958458376820223
    ry_2_3    cone_dt_1_2_2_11_2  -0.038047589313045076
    ry_2_3    cone_dt_1_2_2_11_3  -0.02391771452281814
    ry_2_3    cone_dt_1_2_2_11_4  -0.008157887013753293
    ry_2_3    cone_dt_1_2_2_11_5  0.0625
    ry_2_3    los_dt_0_2_0_2_7_1  0.031249999999999983
    ry_2_3    los_dt_0_2_0_2_8_1  0.0541265877365274
    ry_2_3    los_0_2_0_3_7_1  0.4999999999999997
    ry_2_3    los_0_2_0_3_8_1  0.8660254037844384
    ry_2_3    los_dt_1_2_0_2_1_1  -0.031249999999999997
    ry_2_3    los_dt_1_2_0_2_2_1  -0.05412658773652741
    ry_2_3    los_dt_1_2_0_2_4_1  -0.05412658773652742
    ry_2_3    los_dt_1_2_0_2_5_1  -0.031249999999999997
    ry_2_3    los_dt_1_2_0_2_7_1  0.031249999999999983
    ry_2_3    los_dt_1_2_0_2_8_1  0.0541265877365274
    ry_2_3    los_dt_1_2_0_2_9_1  0.0625
    ry_2_3    los_dt_1_2_0_2_10_1  0.05412658773652741
    ry_2_3    los_dt_1_2_0_2_11_1  0.03125000000000003
    ry_2_3    los_1_2_0_3_1_1  -0.49999999999999994
    ry_2_3    los_1_2_0_3_2_1  -0.8660254037844386
    ry_2_3    los_1_2_0_3_4_1  -0.8660254037844387
    ry_2_3    los_1_2_0_3_5_1  -0.49999999999999994
    ry_2_3    los_1_2_0_3_7_1  0.4999999999999997
    ry_2_3    los_1_2_0_3_8_1  0.8660254037844384
    ry_2_3    los_1_2_0_3_9_1  1
    ry_2_3    los_1_2_0_3_10_1  0.8660254037844386
    ry_2_3    los_1_2_0_3_11_1  0.5000000000000004
    ry_2_3    los_dt_0_2_1_2_1_1  -0.031249999999999997
    ry_2_3    los_dt_0_2_1_2_2_1  -0.05412658773652741
    ry_2_3    los_dt_0_2_1_2_3_1  -0.0625
    ry_2_3    los_dt_0_2_1_2_4_1  -0.05412658773652742
    ry_2_3    los_dt_0_2_1_2_11_1  0.03125000000000003
    ry_2_3    los_0_2_1_3_1_1  -0.49999999999999994
    ry_2_3    los_0_2_1_3_2_1  -0.8660254037844386
    ry_2_3    los_0_2_1_3_3_1  -1
    ry_2_3    los_0_2_1_3_4_1  -0.8660254037844387
    ry_2_3    los_0_2_1_3_11_1  0.5000000000000004
    ry_2_3    los_dt_1_2_1_2_1_1  -0.031249999999999997
    ry_2_3    los_dt_1_2_1_2_2_1  -0.05412658773652741
    ry_2_3    los_dt_1_2_1_2_3_1  -0.0625
    ry_2_3    los_dt_1_2_1_2_4_1  -0.05412658773652742
    ry_2_3    los_dt_1_2_1_2_5_1  -0.031249999999999997
    ry_2_3    los_dt_1_2_1_2_7_1  0.031249999999999983
    ry_2_3    los_dt_1_2_1_2_8_1  0.0541265877365274
    ry_2_3    los_dt_1_2_1_2_9_1  0.0625
    ry_2_3    los_dt_1_2_1_2_10_1  0.05412658773652741
    ry_2_3    los_dt_1_2_1_2_11_1  0.03125000000000003
    ry_2_3    los_1_2_1_3_1_1  -0.49999999999999994
    ry_2_3    los_1_2_1_3_2_1  -0.8660254037844386
    ry_2_3    los_1_2_1_3_3_1  -1
    ry_2_3    los_1_2_1_3_4_1  -0.8660254037844387
    ry_2_3    los_1_2_1_3_5_1  -0.49999999999999994
    ry_2_3    los_1_2_1_3_7_1  0.4999999999999997
    ry_2_3    los_1_2_1_3_8_1  0.8660254037844384
    ry_2_3    los_1_2_1_3_9_1  1
    ry_2_3    los_1_2_1_3_10_1  0.8660254037844386
    ry_2_3    los_1_2_1_3_11_1  0.5000000000000004
    ry_2_3    los_dt_0_2_2_2_1_1  -0.031249999999999997
    ry_2_3    los_dt_0_2_2_2_2_1  -0.05412658773652741
    ry_2_3    los_dt_0_2_2_2_9_1  0.0625
    ry_2_3    los_dt_0_2_2_2_10_1  0.05412658773652741
    ry_2_3    los_dt_0_2_2_2_11_1  0.03125000000000003
    ry_2_3    los_dt_0_2_2_2_13_1  0.01293491194027446
    ry_2_3    los_0_2_2_3_1_1  -0.49999999999999994
    ry_2_3    los_0_2_2_3_2_1  -0.8660254037844386
    ry_2_3    los_0_2_2_3_9_1  1
    ry_2_3    los_0_2_2_3_10_1  0.8660254037844386
    ry_2_3    los_0_2_2_3_11_1  0.5000000000000004
    ry_2_3    los_0_2_2_3_13_1  0.20695859104439135
    ry_2_3    los_dt_1_2_2_2_1_1  -0.031249999999999997
    ry_2_3    los_dt_1_2_2_2_2_1  -0.05412658773652741
    ry_2_3    los_dt_1_2_2_2_5_1  -0.031249999999999997
    ry_2_3    los_dt_1_2_2_2_7_1  0.031249999999999983
    ry_2_3    los_dt_1_2_2_2_8_1  0.0541265877365274
    ry_2_3    los_dt_1_2_2_2_9_1  0.0625
    ry_2_3    los_dt_1_2_2_2_10_1  0.05412658773652741
    ry_2_3    los_dt_1_2_2_2_11_1  0.03125000000000003
    ry_2_3    los_dt_1_2_2_2_12_1  0.06174497039926414
    ry_2_3    los_dt_1_2_2_2_13_1  0.01293491194027446
    ry_2_3    los_dt_1_2_2_2_14_1  -0.06048890667426699
    ry_2_3    los_dt_1_2_2_2_15_1  -0.012875655065615112
    ry_2_3    los_1_2_2_3_1_1  -0.49999999999999994
    ry_2_3    los_1_2_2_3_2_1  -0.8660254037844386
    ry_2_3    los_1_2_2_3_5_1  -0.49999999999999994
    ry_2_3    los_1_2_2_3_7_1  0.4999999999999997
    ry_2_3    los_1_2_2_3_8_1  0.8660254037844384
    ry_2_3    los_1_2_2_3_9_1  1
    ry_2_3    los_1_2_2_3_10_1  0.8660254037844386
    ry_2_3    los_1_2_2_3_11_1  0.5000000000000004
    ry_2_3    los_1_2_2_3_12_1  0.9879195263882262
    ry_2_3    los_1_2_2_3_13_1  0.20695859104439135
    ry_2_3    los_1_2_2_3_14_1  -0.9678225067882719
    ry_2_3    los_1_2_2_3_15_1  -0.2060104810498418
    ry_2_3    seg_2_0_2_0_1  1
    ry_2_3    seg_2_1_2_0_1  1
    ry_2_3    seg_2_1_2_2_1  -1
    ry_2_3    seg_2_2_2_0_1  0.9879195263882262
    ry_2_3    seg_2_2_2_1_1  1
    ry_2_3    seg_2_2_2_2_1  0.20695859104439118
    ry_2_3    seg_2_2_2_4_1  -0.9678225067882719
    ry_2_3    sweep_0_2_2_yp_2  1
    ry_2_3    sweep_0_2_2_yn_2  -1
    ry_2_3    sweep_1_2_2_yp_2  1
    ry_2_3    sweep_1_2_2_yn_2  -1
    ry_2_3    target_0_3_0  -1
    ry_2_3    target_0_3_2  1
    ry_2_3    target_1_3_0  -1
    ry_2_3    target_1_3_2  1
    ry_2_3    wcost_0_0_1  0.4348675367785111
    ry_2_3    wcost_0_0_2  0.8035304331665312
    ry_2_3    wcost_0_0_3  1.0498631051264622
    ry_2_3    wcost_0_0_4  1.1363636363636365
    ry_2_3    wcost_0_0_5  1.0498631051264622
    ry_2_3    wcost_0_0_6  0.8035304331665313
    ry_2_3    wcost_0_0_7  0.43486753677851125
    ry_2_3    wcost_0_0_9  -0.434867536778511
    ry_2_3    wcost_0_0_10  -0.8035304331665312
    ry_2_3    wcost_0_0_11  -1.049863105126462
    ry_2_3    wcost_0_0_12  -1.1363636363636365
    ry_2_3    wcost_0_0_13  -1.049863105126462
    ry_2_3    wcost_0_0_14  -0.8035304331665315
    ry_2_3    wcost_0_0_15  -0.4348675367785118
    ry_2_3    wcost_1_0_1  0.4348675367785111
    ry_2_3    wcost_1_0_2  0.8035304331665312
    ry_2_3    wcost_1_0_3  1.0498631051264622
    ry_2_3    wcost_1_0_4  1.1363636363636365
    ry_2_3    wcost_1_0_5  1.0498631051264622
    ry_2_3    wcost_1_0_6  0.8035304331665313
    ry_2_3    wcost_1_0_7  0.43486753677851125
    ry_2_3    wcost_1_0_9  -0.434867536778511
    ry_2_3    wcost_1_0_10  -0.8035304331665312
    ry_2_3    wcost_1_0_11  -1.049863105126462
    ry_2_3    wcost_1_0_12  -1.1363636363636365
    ry_2_3    wcost_1_0_13  -1.049863105126462
    ry_2_3    wcost_1_0_14  -0.8035304331665315
    ry_2_3    wcost_1_0_15  -0.4348675367785118
    xi_2_3    speed_update_2_2  1
    xi_2_3    rest_2    1
    MARKER0004  'MARKER'  'INTORG'
    bori_2_0_0  ori_onehot_2_0  1
    bori_2_0_1  ori_onehot_2_0  1
    bori_2_0_1  psi_def_2_0  -0.5235987755982988
    bori_2_0_2  ori_onehot_2_0  1
    bori_2_0_2  psi_def_2_0  -1.0471975511965976
    bori_2_0_3  ori_onehot_2_0  1
    bori_2_0_3  psi_def_2_0  -1.5707963267948966
    bori_2_0_4  ori_onehot_2_0  1
    bori_2_0_4  psi_def_2_0  -2.0943951023931953
    bori_2_0_5  ori_onehot_2_0  1
    bori_2_0_5  psi_def_2_0  -2.6179938779914944
    bori_2_0_6  ori_onehot_2_0  1
    bori_2_0_6  psi_def_2_0  -3.141592653589793
    bori_2_0_7  ori_onehot_2_0  1
    bori_2_0_7  psi_def_2_0  -3.665191429188092
    bori_2_0_8  ori_onehot_2_0  1
    bori_2_0_8  psi_def_2_0  -4.1887902047863905
    bori_2_0_9  ori_onehot_2_0  1
    bori_2_0_9  psi_def_2_0  -4.71238898038469
    bori_2_0_10  ori_onehot_2_0  1
    bori_2_0_10  psi_def_2_0  -5.235987755982989
    bori_2_0_11  ori_onehot_2_0  1
    bori_2_0_11  psi_def_2_0  -5.759586531581287
    bori_2_1_0  ori_onehot_2_1  1
    bori_2_1_0  dyn_x_up_2_1_0  0.88
    bori_2_1_0  dyn_x_lo_2_1_0  1.76
    bori_2_1_0  dyn_y_up_2_1_0  0.88
    bori_2_1_0  dyn_y_lo_2_1_0  0.88
    bori_2_1_0  lead_x_up_2_1_0  0.44
    bori_2_1_0  lead_x_lo_2_1_0  0.88
    bori_2_1_0  lead_y_up_2_1_0  0.44
    bori_2_1_0  lead_y_lo_2_1_0  0.44
    bori_2_1_1  ori_onehot_2_1  1
    bori_2_1_1  dyn_x_up_2_1_1  0.88
    bori_2_1_1  dyn_x_lo_2_1_1  1.642102355330306
    bori_2_1_1  dyn_y_up_2_1_1  0.88
    bori_2_1_1  dyn_y_lo_2_1_1  1.3199999999999998
    bori_2_1_1  lead_x_up_2_1_1  0.44
    bori_2_1_1  lead_x_lo_2_1_1  0.821051177665153
    bori_2_1_1  lead_y_up_2_1_1  0.44
    bori_2_1_1  lead_y_lo_2_1_1  0.6599999999999999
    bori_2_1_1  psi_def_2_1  -0.5235987755982988
    bori_2_1_2  ori_onehot_2_1  1
    bori_2_1_2  dyn_x_up_2_1_2  0.88
    bori_2_1_2  dyn_x_lo_2_1_2  1.32
    bori_2_1_2  dyn_y_up_2_1_2  0.88
    bori_2_1_2  dyn_y_lo_2_1_2  1.642102355330306
    bori_2_1_2  lead_x_up_2_1_2  0.44
    bori_2_1_2  lead_x_lo_2_1_2  0.66
    bori_2_1_2  lead_y_up_2_1_2  0.44
    bori_2_1_2  lead_y_lo_2_1_2  0.821051177665153
    bori_2_1_2  psi_def_2_1  -1.0471975511965976
    bori_2_1_3  ori_onehot_2_1  1
    bori_2_1_3  dyn_x_up_2_1_3  0.88
    bori_2_1_3  dyn_x_lo_2_1_3  0.88
    bori_2_1_3  dyn_y_up_2_1_3  0.88
    bori_2_1_3  dyn_y_lo_2_1_3  1.76
    bori_2_1_3  lead_x_up_2_1_3  0.44
    bori_2_1_3  lead_x_lo_2_1_3  0.44
    bori_2_1_3  lead_y_up_2_1_3  0.44
    bori_2_1_3  lead_y_lo_2_1_3  0.88
    bori_2_1_3  psi_def_2_1  -1.5707963267948966
    bori_2_1_4  ori_onehot_2_1  1
    bori_2_1_4  dyn_x_up_2_1_4  1.3199999999999998
    bori_2_1_4  dyn_x_lo_2_1_4  0.88
    bori_2_1_4  dyn_y_up_2_1_4  0.88
    bori_2_1_4  dyn_y_lo_2_1_4  1.642102355330306
    bori_2_1_4  lead_x_up_2_1_4  0.6599999999999999
    bori_2_1_4  lead_x_lo_2_1_4  0.44
    bori_2_1_4  lead_y_up_2_1_4  0.44
    bori_2_1_4  lead_y_lo_2_1_4  0.821051177665153
    bori_2_1_4  psi_def_2_1  -2.0943951023931953
    bori_2_1_5  ori_onehot_2_1  1
    bori_2_1_5  dyn_x_up_2_1_5  1.642102355330306
    bori_2_1_5  dyn_x_lo_2_1_5  0.88
    bori_2_1_5  dyn_y_up_2_1_5  0.88
    bori_2_1_5  dyn_y_lo_2_1_5  1.3199999999999998
    bori_2_1_5  lead_x_up_2_1_5  0.821051177665153
    bori_2_1_5  lead_x_lo_2_1_5  0.44
    bori_2_1_5  lead_y_up_2_1_5  0.44
    bori_2_1_5  lead_y_lo_2_1_5  0.6599999999999999
    bori_2_1_5  psi_def_2_1  -2.6179938779914944
    bori_2_1_6  ori_onehot_2_1  1
    bori_2_1_6  dyn_x_up_2_1_6  1.76
    bori_2_1_6  dyn_x_lo_2_1_6  0.88
    bori_2_1_6  dyn_y_up_2_1_6  0.88
    bori_2_1_6  dyn_y_lo_2_1_6  0.88
    bori_2_1_6  lead_x_up_2_1_6  0.88
    bori_2_1_6  lead_x_lo_2_1_6  0.44
    bori_2_1_6  lead_y_up_2_1_6  0.44
    bori_2_1_6  lead_y_lo_2_1_6  0.44
    bori_2_1_6  psi_def_2_1  -3.141592653589793
    bori_2_1_7  ori_onehot_2_1  1
    bori_2_1_7  dyn_x_up_2_1_7  1.642102355330306
    bori_2_1_7  dyn_x_lo_2_1_7  0.88
    bori_2_1_7  dyn_y_up_2_1_7  1.3199999999999998
    bori_2_1_7  dyn_y_lo_2_1_7  0.88
    bori_2_1_7  lead_x_up_2_1_7  0.821051177665153
    bori_2_1_7  lead_x_lo_2_1_7  0.44
    bori_2_1_7  lead_y_up_2_1_7  0.6599999999999999
    bori_2_1_7  lead_y_lo_2_1_7  0.44
    bori_2_1_7  psi_def_2_1  -3.665191429188092
    bori_2_1_8  ori_onehot_2_1  1
    bori_2_1_8  dyn_x_up_2_1_8  1.3200000000000003
    bori_2_1_8  dyn_x_lo_2_1_8  0.88
    bori_2_1_8  dyn_y_up_2_1_8  1.6421023553303058
    bori_2_1_8  dyn_y_lo_2_1_8  0.88
    bori_2_1_8  lead_x_up_2_1_8  0.6600000000000001
    bori_2_1_8  lead_x_lo_2_1_8  0.44
    bori_2_1_8  lead_y_up_2_1_8  0.8210511776651529
    bori_2_1_8  lead_y_lo_2_1_8  0.44
    bori_2_1_8  psi_def_2_1  -4.1887902047863905
    bori_2_1_9  ori_onehot_2_1  1
    bori_2_1_9  dyn_x_up_2_1_9  0.88
    bori_2_1_9  dyn_x_lo_2_1_9  0.88
    bori_2_1_9  dyn_y_up_2_1_9  1.76
    bori_2_1_9  dyn_y_lo_2_1_9  0.88
    bori_2_1_9  lead_x_up_2_1_9  0.44
    bori_2_1_9  lead_x_lo_2_1_9  0.44
    bori_2_1_9  lead_y_up_2_1_9  0.88
    bori_2_1_9  lead_y_lo_2_1_9  0.44
    bori_2_1_9  psi_def_2_1  -4.71238898038469
    bori_2_1_10  ori_onehot_2_1  1
    bori_2_1_10  dyn_x_up_2_1_10  0.88
    bori_2_1_10  dyn_x_lo_2_1_10  1.32
    bori_2_1_10  dyn_y_up_2_1_10  1.642102355330306
    bori_2_1_10  dyn_y_lo_2_1_10  0.88
    bori_2_1_10  lead_x_up_2_1_10  0.44
    bori_2_1_10  lead_x_lo_2_1_10  0.66
    bori_2_1_10  lead_y_up_2_1_10  0.821051177665153
    bori_2_1_10  lead_y_lo_2_1_10  0.44
    bori_2_1_10  psi_def_2_1  -5.235987755982989
    bori_2_1_11  ori_onehot_2_1  1
    bori_2_1_11  dyn_x_up_2_1_11  0.88
    bori_2_1_11  dyn_x_lo_2_1_11  1.6421023553303058
    bori_2_1_11  dyn_y_up_2_1_11  1.3200000000000003
    bori_2_1_11  dyn_y_lo_2_1_11  0.88
    bori_2_1_11  lead_x_up_2_1_11  0.44
    bori_2_1_11  lead_x_lo_2_1_11  0.8210511776651529
    bori_2_1_11  lead_y_up_2_1_11  0.6600000000000001
    bori_2_1_11  lead_y_lo_2_1_11  0.44
    bori_2_1_11  psi_def_2_1  -5.759586531581287
    bori_2_2_0  ori_onehot_2_2  1
    bori_2_2_0  dyn_x_up_2_2_0  0.88
    bori_2_2_0  dyn_x_lo_2_2_0  1.76
    bori_2_2_0  dyn_y_up_2_2_0  0.88
    bori_2_2_0  dyn_y_lo_2_2_0  0.88
    bori_2_2_0  lead_x_up_2_2_0  0.44
    bori_2_2_0  lead_x_lo_2_2_0  0.88
    bori_2_2_0  lead_y_up_2_2_0  0.44
    bori_2_2_0  lead_y_lo_2_2_0  0.44
    bori_2_2_1  ori_onehot_2_2  1
    bori_2_2_1  dyn_x_up_2_2_1  0.88
    bori_2_2_1  dyn_x_lo_2_2_1  1.642102355330306
    bori_2_2_1  dyn_y_up_2_2_1  0.88
    bori_2_2_1  dyn_y_lo_2_2_1  1.3199999999999998
    bori_2_2_1  lead_x_up_2_2_1  0.44
    bori_2_2_1  lead_x_lo_2_2_1  0.821051177665153
    bori_2_2_1  lead_y_up_2_2_1  0.44
    bori_2_2_1  lead_y_lo_2_2_1  0.6599999999999999
    bori_2_2_1  psi_def_2_2  -0.5235987755982988
    bori_2_2_2  ori_onehot_2_2  1
    bori_2_2_2  dyn_x_up_2_2_2  0.88
    bori_2_2_2  dyn_x_lo_2_2_2  1.32
    bori_2_2_2  dyn_y_up_2_2_2  0.88
    bori_2_2_2  dyn_y_lo_2_2_2  1.642102355330306
    bori_2_2_2  lead_x_up_2_2_2  0.44
    bori_2_2_2  lead_x_lo_2_2_2  0.66
    bori_2_2_2  lead_y_up_2_2_2  0.44
    bori_2_2_2  lead_y_lo_2_2_2  0.821051177665153
    bori_2_2_2  psi_def_2_2  -1.0471975511965976
    bori_2_2_3  ori_onehot_2_2  1
    bori_2_2_3  dyn_x_up_2_2_3  0.88
    bori_2_2_3  dyn_x_lo_2_2_3  0.88
    bori_2_2_3  dyn_y_up_2_2_3  0.88
    bori_2_2_3  dyn_y_lo_2_2_3  1.76
    bori_2_2_3  lead_x_up_2_2_3  0.44
    bori_2_2_3  lead_x_lo_2_2_3  0.44
    bori_2_2_3  lead_y_up_2_2_3  0.44
    bori_2_2_3  lead_y_lo_2_2_3  0.88
    bori_2_2_3  psi_def_2_2  -1.5707963267948966
    bori_2_2_4  ori_onehot_2_2  1
    bori_2_2_4  dyn_x_up_2_2_4  1.3199999999999998
    bori_2_2_4  dyn_x_lo_2_2_4  0.88
    bori_2_2_4  dyn_y_up_2_2_4  0.88
    bori_2_2_4  dyn_y_lo_2_2_4  1.642102355330306
    bori_2_2_4  lead_x_up_2_2_4  0.6599999999999999
    bori_2_2_4  lead_x_lo_2_2_4  0.44
    bori_2_2_4  lead_y_up_2_2_4  0.44
    bori_2_2_4  lead_y_lo_2_2_4  0.821051177665153
    bori_2_2_4  psi_def_2_2  -2.0943951023931953
    bori_2_2_5  ori_onehot_2_2  1
    bori_2_2_5  dyn_x_up_2_2_5  1.642102355330306
    bori_2_2_5  dyn_x_lo_2_2_5  0.88
    bori_2_2_5  dyn_y_up_2_2_5  0.88
    bori_2_2_5  dyn_y_lo_2_2_5  1.3199999999999998
    bori_2_2_5  lead_x_up_2_2_5  0.821051177665153
    bori_2_2_5  lead_x_lo_2_2_5  0.44
    bori_2_2_5  lead_y_up_2_2_5  0.44
    bori_2_2_5  lead_y_lo_2_2_5  0.6599999999999999
    bori_2_2_5  psi_def_2_2  -2.6179938779914944
    bori_2_2_6  ori_onehot_2_2  1
    bori_2_2_6  dyn_x_up_2_2_6  1.76
    bori_2_2_6  dyn_x_lo_2_2_6  0.88
    bori_2_2_6  dyn_y_up_2_2_6  0.88
    bori_2_2_6  dyn_y_lo_2_2_6  0.88
    bori_2_2_6  lead_x_up_2_2_6  0.88
    bori_2_2_6  lead_x_lo_2_2_6  0.44
    bori_2_2_6  lead_y_up_2_2_6  0.44
    bori_2_2_6  lead_y_lo_2_2_6  0.44
    bori_2_2_6  psi_def_2_2  -3.141592653589793
    bori_2_2_7  ori_onehot_2_2  1
    bori_2_2_7  dyn_x_up_2_2_7  1.642102355330306
    bori_2_2_7  dyn_x_lo_2_2_7  0.88
    bori_2_2_7  dyn_y_up_2_2_7  1.3199999999999998
    bori_2_2_7  dyn_y_lo_2_2_7  0.88
    bori_2_2_7  lead_x_up_2_2_7  0.821051177665153
    bori_2_2_7  lead_x_lo_2_2_7  0.44
    bori_2_2_7  lead_y_up_2_2_7  0.6599999999999999
    bori_2_2_7  lead_y_lo_2_2_7  0.44
    bori_2_2_7  psi_def_2_2  -3.665191429188092
    bori_2_2_8  ori_onehot_2_2  1
    bori_2_2_8  dyn_x_up_2_2_8  1.3200000000000003
    bori_2_2_8  dyn_x_lo_2_2_8  0.88
    bori_2_2_8  dyn_y_up_2_2_8  1.6421023553303058
    bori_2_2_8  dyn_y_lo_2_2_8  0.88
    bori_2_2_8  lead_x_up_2_2_8  0.6600000000000001
    bori_2_2_8  lead_x_lo_2_2_8  0.44
    bori_2_2_8  lead_y_up_2_2_8  0.8210511776651529
    bori_2_2_8  lead_y_lo_2_2_8  0.44
    bori_2_2_8  psi_def_2_2  -4.1887902047863905
    bori_2_2_9  ori_onehot_2_2  1
    bori_2_2_9  dyn_x_up_2_2_9  0.88
    bori_2_2_9  dyn_x_lo_2_2_9  0.88
    bori_2_2_9  dyn_y_up_2_2_9  1.76
    bori_2_2_9  dyn_y_lo_2_2_9  0.88
    bori_2_2_9  lead_x_up_2_2_9  0.44
    bori_2_2_9  lead_x_lo_2_2_9  0.44
    bori_2_2_9  lead_y_up_2_2_9  0.88
    bori_2_2_9  lead_y_lo_2_2_9  0.44
    bori_2_2_9  psi_def_2_2  -4.71238898038469
    bori_2_2_10  ori_onehot_2_2  1
    bori_2_2_10  dyn_x_up_2_2_10  0.88
    bori_2_2_10  dyn_x_lo_2_2_10  1.32
    bori_2_2_10  dyn_y_up_2_2_10  1.642102355330306
    bori_2_2_10  dyn_y_lo_2_2_10  0.88
    bori_2_2_10  lead_x_up_2_2_10  0.44
    bori_2_2_10  lead_x_lo_2_2_10  0.66
    bori_2_2_10  lead_y_up_2_2_10  0.821051177665153
    bori_2_2_10  lead_y_lo_2_2_10  0.44
    bori_2_2_10  psi_def_2_2  -5.235987755982989
    bori_2_2_11  ori_onehot_2_2  1
    bori_2_2_11  dyn_x_up_2_2_11  0.88
    bori_2_2_11  dyn_x_lo_2_2_11  1.6421023553303058
    bori_2_2_11  dyn_y_up_2_2_11  1.3200000000000003
    bori_2_2_11  dyn_y_lo_2_2_11  0.88
    bori_2_2_11  lead_x_up_2_2_11  0.44
    bori_2_2_11  lead_x_lo_2_2_11  0.8210511776651529
    bori_2_2_11  lead_y_up_2_2_11  0.6600000000000001
    bori_2_2_11  lead_y_lo_2_2_11  0.44
    bori_2_2_11  psi_def_2_2  -5.759586531581287
    bori_2_3_0  ori_onehot_2_3  1
    bori_2_3_0  wcost_0_0_0  0.4986206320627814
    bori_2_3_0  wcost_0_0_1  0.4986206320627814
    bori_2_3_0  wcost_0_0_2  0.4986206320627814
    bori_2_3_0  wcost_0_0_3  0.4986206320627814
    bori_2_3_0  wcost_0_0_4  0.4986206320627814
    bori_2_3_0  wcost_0_0_5  0.4986206320627814
    bori_2_3_0  wcost_0_0_6  0.4986206320627814
    bori_2_3_0  wcost_0_0_7  0.4986206320627814
    bori_2_3_0  wcost_0_0_8  0.4986206320627814
    bori_2_3_0  wcost_0_0_9  0.4986206320627814
    bori_2_3_0  wcost_0_0_10  0.4986206320627814
    bori_2_3_0  wcost_0_0_11  0.4986206320627814
    bori_2_3_0  wcost_0_0_12  0.4986206320627814
    bori_2_3_0  wcost_0_0_13  0.4986206320627814
    bori_2_3_0  wcost_0_0_14  0.4986206320627814
    bori_2_3_0  wcost_0_0_15  0.4986206320627814
    bori_2_3_0  wcost_1_0_0  0.03725612501497444
    bori_2_3_0  wcost_1_0_1  0.03725612501497444
    bori_2_3_0  wcost_1_0_2  0.03725612501497444
    bori_2_3_0  wcost_1_0_3  0.03725612501497444
    bori_2_3_0  wcost_1_0_4  0.03725612501497444
    bori_2_3_0  wcost_1_0_5  0.03725612501497444
    bori_2_3_0  wcost_1_0_6  0.03725612501497444
    bori_2_3_0  wcost_1_0_7  0.03725612501497444
    bori_2_3_0  wcost_1_0_8  0.03725612501497444
    bori_2_3_0  wcost_1_0_9  0.03725612501497444
    bori_2_3_0  wcost_1_0_10  0.03725612501497444
    bori_2_3_0  wcost_1_0_11  0.03725612501497444
    bori_2_3_0  wcost_1_0_12  0.03725612501497444
    bori_2_3_0  wcost_1_0_13  0.03725612501497444
    bori_2_3_0  wcost_1_0_14  0.03725612501497444
    bori_2_3_0  wcost_1_0_15  0.03725612501497444
    bori_2_3_1  ori_onehot_2_3  1
    bori_2_3_1  psi_def_2_3  -0.5235987755982988
    bori_2_3_1  wcost_0_0_0  0.1331789507729747
    bori_2_3_1  wcost_0_0_1  0.1331789507729747
    bori_2_3_1  wcost_0_0_2  0.1331789507729747
    bori_2_3_1  wcost_0_0_3  0.1331789507729747
    bori_2_3_1  wcost_0_0_4  0.1331789507729747
    bori_2_3_1  wcost_0_0_5  0.1331789507729747
    bori_2_3_1  wcost_0_0_6  0.1331789507729747
    bori_2_3_1  wcost_0_0_7  0.1331789507729747
    bori_2_3_1  wcost_0_0_8  0.1331789507729747
    bori_2_3_1  wcost_0_0_9  0.1331789507729747
    bori_2_3_1  wcost_0_0_10  0.1331789507729747
    bori_2_3_1  wcost_0_0_11  0.1331789507729747
    bori_2_3_1  wcost_0_0_12  0.1331789507729747
    bori_2_3_1  wcost_0_0_13  0.1331789507729747
    bori_2_3_1  wcost_0_0_14  0.1331789507729747
    bori_2_3_1  wcost_0_0_15  0.1331789507729747
    bori_2_3_1  wcost_1_0_0  0.30144680897769494
    bori_2_3_1  wcost_1_0_1  0.30144680897769494
    bori_2_3_1  wcost_1_0_2  0.30144680897769494
    bori_2_3_1  wcost_1_0_3  0.30144680897769494
    bori_2_3_1  wcost_1_0_4  0.30144680897769494
    bori_2_3_1  wcost_1_0_5  0.30144680897769494
    bori_2_3_1  wcost_1_0_6  0.30144680897769494
    bori_2_3_1  wcost_1_0_7  0.30144680897769494
    bori_2_3_1  wcost_1_0_8  0.30144680897769494
    bori_2_3_1  wcost_1_0_9  0.30144680897769494
    bori_2_3_1  wcost_1_0_10  0.30144680897769494
    bori_2_3_1  wcost_1_0_11  0.30144680897769494
    bori_2_3_1  wcost_1_0_12  0.30144680897769494
    bori_2_3_1  wcost_1_0_13  0.30144680897769494
    bori_2_3_1  wcost_1_0_14  0.30144680897769494
    bori_2_3_1  wcost_1_0_15  0.30144680897769494
    bori_2_3_2  ori_onehot_2_3  1
    bori_2_3_2  psi_def_2_3  -1.0471975511965976
    bori_2_3_2  wcost_1_0_0  0.7900703813600005
    bori_2_3_2  wcost_1_0_1  0.7900703813600005
    bori_2_3_2  wcost_1_0_2  0.7900703813600005
    bori_2_3_2  wcost_1_0_3  0.7900703813600005
    bori_2_3_2  wcost_1_0_4  0.7900703813600005
    bori_2_3_2  wcost_1_0_5  0.7900703813600005
    bori_2_3_2  wcost_1_0_6  0.7900703813600005
    bori_2_3_2  wcost_1_0_7  0.7900703813600005
    bori_2_3_2  wcost_1_0_8  0.7900703813600005
    bori_2_3_2  wcost_1_0_9  0.7900703813600005
    bori_2_3_2  wcost_1_0_10  0.7900703813600005
    bori_2_3_2  wcost_1_0_11  0.7900703813600005
    bori_2_3_2  wcost_1_0_12  0.7900703813600005
    bori_2_3_2  wcost_1_0_13  0.7900703813600005
    bori_2_3_2  wcost_1_0_14  0.7900703813600005
    bori_2_3_2  wcost_1_0_15  0.7900703813600005
    bori_2_3_3  ori_onehot_2_3  1
    bori_2_3_3  psi_def_2_3  -1.5707963267948966
    bori_2_3_3  wcost_1_0_0  1.301446808977695
    bori_2_3_3  wcost_1_0_1  1.301446808977695
    bori_2_3_3  wcost_1_0_2  1.301446808977695
    bori_2_3_3  wcost_1_0_3  1.301446808977695
    bori_2_3_3  wcost_1_0_4  1.301446808977695
    bori_2_3_3  wcost_1_0_5  1.301446808977695
    bori_2_3_3  wcost_1_0_6  1.301446808977695
    bori_2_3_3  wcost_1_0_7  1.301446808977695
    bori_2_3_3  wcost_1_0_8  1.301446808977695
    bori_2_3_3  wcost_1_0_9  1.301446808977695
    bori_2_3_3  wcost_1_0_10  1.301446808977695
    bori_2_3_3  wcost_1_0_11  1.301446808977695
    bori_2_3_3  wcost_1_0_12  1.301446808977695
    bori_2_3_3  wcost_1_0_13  1.301446808977695
    bori_2_3_3  wcost_1_0_14  1.301446808977695
    bori_2_3_3  wcost_1_0_15  1.301446808977695
    bori_2_3_4  ori_onehot_2_3  1
    bori_2_3_4  psi_def_2_3  -2.0943951023931953
    bori_2_3_4  wcost_1_0_0  1.2844418686699488
    bori_2_3_4  wcost_1_0_1  1.2844418686699488
    bori_2_3_4  wcost_1_0_2  1.2844418686699488
    bori_2_3_4  wcost_1_0_3  1.2844418686699488
    bori_2_3_4  wcost_1_0_4  1.2844418686699488
    bori_2_3_4  wcost_1_0_5  1.2844418686699488
    bori_2_3_4  wcost_1_0_6  1.2844418686699488
    bori_2_3_4  wcost_1_0_7  1.2844418686699488
    bori_2_3_4  wcost_1_0_8  1.2844418686699488
    bori_2_3_4  wcost_1_0_9  1.2844418686699488
    bori_2_3_4  wcost_1_0_10  1.2844418686699488
    bori_2_3_4  wcost_1_0_11  1.2844418686699488
    bori_2_3_4  wcost_1_0_12  1.2844418686699488
    bori_2_3_4  wcost_1_0_13  1.2844418686699488
    bori_2_3_4  wcost_1_0_14  1.2844418686699488
    bori_2_3_4  wcost_1_0_15  1.2844418686699488
    bori_2_3_5  ori_onehot_2_3  1
    bori_2_3_5  psi_def_2_3  -2.6179938779914944
    bori_2_3_5  wcost_1_0_0  0.7606169607673078
    bori_2_3_5  wcost_1_0_1  0.7606169607673078
    bori_2_3_5  wcost_1_0_2  0.7606169607673078
    bori_2_3_5  wcost_1_0_3  0.7606169607673078
    bori_2_3_5  wcost_1_0_4  0.7606169607673078
    bori_2_3_5  wcost_1_0_5  0.7606169607673078
    bori_2_3_5  wcost_1_0_6  0.7606169607673078
    bori_2_3_5  wcost_1_0_7  0.7606169607673078
    bori_2_3_5  wcost_1_0_8  0.7606169607673078
    bori_2_3_5  wcost_1_0_9  0.7606169607673078
    bori_2_3_5  wcost_1_0_10  0.7606169607673078
    bori_2_3_5  wcost_1_0_11  0.7606169607673078
    bori_2_3_5  wcost_1_0_12  0.7606169607673078
    bori_2_3_5  wcost_1_0_13  0.7606169607673078
    bori_2_3_5  wcost_1_0_14  0.7606169607673078
    bori_2_3_5  wcost_1_0_15  0.7606169607673078
    bori_2_3_6  ori_onehot_2_3  1
    bori_2_3_6  psi_def_2_3  -3.141592653589793
    bori_2_3_6  wcost_0_0_0  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_1  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_2  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_3  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_4  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_5  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_6  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_7  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_8  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_9  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_10  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_11  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_12  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_13  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_14  1.2696058477867922e-6
    bori_2_3_6  wcost_0_0_15  1.2696058477867922e-6
    bori_2_3_6  wcost_1_0_0  0.284441868669949
    bori_2_3_6  wcost_1_0_1  0.284441868669949
    bori_2_3_6  wcost_1_0_2  0.284441868669949
    bori_2_3_6  wcost_1_0_3  0.284441868669949
    bori_2_3_6  wcost_1_0_4  0.284441868669949
    bori_2_3_6  wcost_1_0_5  0.284441868669949
    bori_2_3_6  wcost_1_0_6  0.284441868669949
    bori_2_3_6  wcost_1_0_7  0.284441868669949
    bori_2_3_6  wcost_1_0_8  0.284441868669949
    bori_2_3_6  wcost_1_0_9  0.284441868669949
    bori_2_3_6  wcost_1_0_10  0.284441868669949
    bori_2_3_6  wcost_1_0_11  0.284441868669949
    bori_2_3_6  wcost_1_0_12  0.284441868669949
    bori_2_3_6  wcost_1_0_13  0.284441868669949
    bori_2_3_6  wcost_1_0_14  0.284441868669949
    bori_2_3_6  wcost_1_0_15  0.284441868669949
    bori_2_3_7  ori_onehot_2_3  1
    bori_2_3_7  psi_def_2_3  -3.665191429188092
    bori_2_3_7  wcost_0_0_0  0.13477244067998229
    bori_2_3_7  wcost_0_0_1  0.13477244067998229
    bori_2_3_7  wcost_0_0_2  0.13477244067998229
    bori_2_3_7  wcost_0_0_3  0.13477244067998229
    bori_2_3_7  wcost_0_0_4  0.13477244067998229
    bori_2_3_7  wcost_0_0_5  0.13477244067998229
    bori_2_3_7  wcost_0_0_6  0.13477244067998229
    bori_2_3_7  wcost_0_0_7  0.13477244067998229
    bori_2_3_7  wcost_0_0_8  0.13477244067998229
    bori_2_3_7  wcost_0_0_9  0.13477244067998229
    bori_2_3_7  wcost_0_0_10  0.13477244067998229
    bori_2_3_7  wcost_0_0_11  0.13477244067998229
    bori_2_3_7  wcost_0_0_12  0.13477244067998229
    bori_2_3_7  wcost_0_0_13  0.13477244067998229
    bori_2_3_7  wcost_0_0_14  0.13477244067998229
    bori_2_3_7  wcost_0_0_15  0.13477244067998229
    bori_2_3_7  wcost_1_0_0  0.031031884872501414
    bori_2_3_7  wcost_1_0_1  0.031031884872501414
    bori_2_3_7  wcost_1_0_2  0.031031884872501414
    bori_2_3_7  wcost_1_0_3  0.031031884872501414
    bori_2_3_7  wcost_1_0_4  0.031031884872501414
    bori_2_3_7  wcost_1_0_5  0.031031884872501414
    bori_2_3_7  wcost_1_0_6  0.031031884872501414
    bori_2_3_7  wcost_1_0_7  0.031031884872501414
    bori_2_3_7  wcost_1_0_8  0.031031884872501414
    bori_2_3_7  wcost_1_0_9  0.031031884872501414
    bori_2_3_7  wcost_1_0_10  0.031031884872501414
    bori_2_3_7  wcost_1_0_11  0.031031884872501414
    bori_2_3_7  wcost_1_0_12  0.031031884872501414
    bori_2_3_7  wcost_1_0_13  0.031031884872501414
    bori_2_3_7  wcost_1_0_14  0.031031884872501414
    bori_2_3_7  wcost_1_0_15  0.031031884872501414
    bori_2_3_8  ori_onehot_2_3  1
    bori_2_3_8  psi_def_2_3  -4.1887902047863905
    bori_2_3_8  wcost_0_0_0  0.5013819071489141
    bori_2_3_8  wcost_0_0_1  0.5013819071489141
    bori_2_3_8  wcost_0_0_2  0.5013819071489141
    bori_2_3_8  wcost_0_0_3  0.5013819071489141
    bori_2_3_8  wcost_0_0_4  0.5013819071489141
    bori_2_3_8  wcost_0_0_5  0.5013819071489141
    bori_2_3_8  wcost_0_0_6  0.5013819071489141
    bori_2_3_8  wcost_0_0_7  0.5013819071489141
    bori_2_3_8  wcost_0_0_8  0.5013819071489141
    bori_2_3_8  wcost_0_0_9  0.5013819071489141
    bori_2_3_8  wcost_0_0_10  0.5013819071489141
    bori_2_3_8  wcost_0_0_11  0.5013819071489141
    bori_2_3_8  wcost_0_0_12  0.5013819071489141
    bori_2_3_8  wcost_0_0_13  0.5013819071489141
    bori_2_3_8  wcost_0_0_14  0.5013819071489141
    bori_2_3_8  wcost_0_0_15  0.5013819071489141
    bori_2_3_9  ori_onehot_2_3  1
    bori_2_3_9  psi_def_2_3  -4.71238898038469
    bori_2_3_9  wcost_0_0_0  1.1347724406799822
    bori_2_3_9  wcost_0_0_1  1.1347724406799822
    bori_2_3_9  wcost_0_0_2  1.1347724406799822
    bori_2_3_9  wcost_0_0_3  1.1347724406799822
    bori_2_3_9  wcost_0_0_4  1.1347724406799822
    bori_2_3_9  wcost_0_0_5  1.1347724406799822
    bori_2_3_9  wcost_0_0_6  1.1347724406799822
    bori_2_3_9  wcost_0_0_7  1.1347724406799822
    bori_2_3_9  wcost_0_0_8  1.1347724406799822
    bori_2_3_9  wcost_0_0_9  1.1347724406799822
    bori_2_3_9  wcost_0_0_10  1.1347724406799822
    bori_2_3_9  wcost_0_0_11  1.1347724406799822
    bori_2_3_9  wcost_0_0_12  1.1347724406799822
    bori_2_3_9  wcost_0_0_13  1.1347724406799822
    bori_2_3_9  wcost_0_0_14  1.1347724406799822
    bori_2_3_9  wcost_0_0_15  1.1347724406799822
    bori_2_3_10  ori_onehot_2_3  1
    bori_2_3_10  psi_def_2_3  -5.235987755982989
    bori_2_3_10  wcost_0_0_0  1.4986206320627815
    bori_2_3_10  wcost_0_0_1  1.4986206320627815
    bori_2_3_10  wcost_0_0_2  1.4986206320627815
    bori_2_3_10  wcost_0_0_3  1.4986206320627815
    bori_2_3_10  wcost_0_0_4  1.4986206320627815
    bori_2_3_10  wcost_0_0_5  1.4986206320627815
    bori_2_3_10  wcost_0_0_6  1.4986206320627815
    bori_2_3_10  wcost_0_0_7  1.4986206320627815
    bori_2_3_10  wcost_0_0_8  1.4986206320627815
    bori_2_3_10  wcost_0_0_9  1.4986206320627815
    bori_2_3_10  wcost_0_0_10  1.4986206320627815
    bori_2_3_10  wcost_0_0_11  1.4986206320627815
    bori_2_3_10  wcost_0_0_12  1.4986206320627815
    bori_2_3_10  wcost_0_0_13  1.4986206320627815
    bori_2_3_10  wcost_0_0_14  1.4986206320627815
    bori_2_3_10  wcost_0_0_15  1.4986206320627815
    bori_2_3_11  ori_onehot_2_3  1
    bori_2_3_11  psi_def_2_3  -5.759586531581287
    bori_2_3_11  wcost_0_0_0  1.1315854608659677
    bori_2_3_11  wcost_0_0_1  1.1315854608659677
    bori_2_3_11  wcost_0_0_2  1.1315854608659677
    bori_2_3_11  wcost_0_0_3  1.1315854608659677
    bori_2_3_11  wcost_0_0_4  1.1315854608659677
    bori_2_3_11  wcost_0_0_5  1.1315854608659677
    bori_2_3_11  wcost_0_0_6  1.1315854608659677
    bori_2_3_11  wcost_0_0_7  1.1315854608659677
    bori_2_3_11  wcost_0_0_8  1.1315854608659677
    bori_2_3_11  wcost_0_0_9  1.1315854608659677
    bori_2_3_11  wcost_0_0_10  1.1315854608659677
    bori_2_3_11  wcost_0_0_11  1.1315854608659677
    bori_2_3_11  wcost_0_0_12  1.1315854608659677
    bori_2_3_11  wcost_0_0_13  1.1315854608659677
    bori_2_3_11  wcost_0_0_14  1.1315854608659677
    bori_2_3_11  wcost_0_0_15  1.1315854608659677
    MARKER0005  'MARKER'  'INTEND'
    a_2_0     sigma_def_2_0  -8
    a_2_0     speed_update_2_0  -4
    a_2_0     aabs_p_2_0  -1
    a_2_0     aabs_n_2_0  1
    sigma_2_0  sigma_def_2_0  1
    sigma_2_0  dyn_x_up_2_0_2  -0.5000000000000001
    sigma_2_0  dyn_x_lo_2_0_2  0.5000000000000001
    sigma_2_0  dyn_y_up_2_0_2  -0.8660254037844386
    sigma_2_0  dyn_y_lo_2_0_2  0.8660254037844386
    dx_2_0    dx_def_2_0  1
    dx_2_0    dyn_x_up_2_0_2  1
    dx_2_0    dyn_x_lo_2_0_2  -1
    dy_2_0    dy_def_2_0  1
    dy_2_0    dyn_y_up_2_0_2  1
    dy_2_0    dyn_y_lo_2_0_2  -1
    a_2_1     sigma_def_2_1  -8
    a_2_1     speed_update_2_1  -4
    a_2_1     aabs_p_2_1  -1
    a_2_1     aabs_n_2_1  1
    sigma_2_1  sigma_def_2_1  1
    sigma_2_1  dyn_x_up_2_1_0  -1
    sigma_2_1  dyn_x_lo_2_1_0  1
    sigma_2_1  dyn_x_up_2_1_1  -0.8660254037844387
    sigma_2_1  dyn_x_lo_2_1_1  0.8660254037844387
    sigma_2_1  dyn_y_up_2_1_1  -0.49999999999999994
    sigma_2_1  dyn_y_lo_2_1_1  0.49999999999999994
    sigma_2_1  dyn_x_up_2_1_2  -0.5000000000000001
    sigma_2_1  dyn_x_lo_2_1_2  0.5000000000000001
    sigma_2_1  dyn_y_up_2_1_2  -0.8660254037844386
    sigma_2_1  dyn_y_lo_2_1_2  0.8660254037844386
    sigma_2_1  dyn_y_up_2_1_3  -1
    sigma_2_1  dyn_y_lo_2_1_3  1
    sigma_2_1  dyn_x_up_2_1_4  0.4999999999999998
    sigma_2_1  dyn_x_lo_2_1_4  -0.4999999999999998
    sigma_2_1  dyn_y_up_2_1_4  -0.8660254037844387
    sigma_2_1  dyn_y_lo_2_1_4  0.8660254037844387
    sigma_2_1  dyn_x_up_2_1_5  0.8660254037844387
    sigma_2_1  dyn_x_lo_2_1_5  -0.8660254037844387
    sigma_2_1  dyn_y_up_2_1_5  -0.49999999999999994
    sigma_2_1  dyn_y_lo_2_1_5  0.49999999999999994
    sigma_2_1  dyn_x_up_2_1_6  1
    sigma_2_1  dyn_x_lo_2_1_6  -1
    sigma_2_1  dyn_x_up_2_1_7  0.8660254037844388
    sigma_2_1  dyn_x_lo_2_1_7  -0.8660254037844388
    sigma_2_1  dyn_y_up_2_1_7  0.4999999999999997
    sigma_2_1  dyn_y_lo_2_1_7  -0.4999999999999997
    sigma_2_1  dyn_x_up_2_1_8  0.5000000000000004
    sigma_2_1  dyn_x_lo_2_1_8  -0.5000000000000004
    sigma_2_1  dyn_y_up_2_1_8  0.8660254037844384
    sigma_2_1  dyn_y_lo_2_1_8  -0.8660254037844384
    sigma_2_1  dyn_y_up_2_1_9  1
    sigma_2_1  dyn_y_lo_2_1_9  -1
    sigma_2_1  dyn_x_up_2_1_10  -0.5000000000000001
    sigma_2_1  dyn_x_lo_2_1_10  0.5000000000000001
    sigma_2_1  dyn_y_up_2_1_10  0.8660254037844386
    sigma_2_1  dyn_y_lo_2_1_10  -0.8660254037844386
    sigma_2_1  dyn_x_up_2_1_11  -0.8660254037844384
    sigma_2_1  dyn_x_lo_2_1_11  0.8660254037844384
    sigma_2_1  dyn_y_up_2_1_11  0.5000000000000004
    sigma_2_1  dyn_y_lo_2_1_11  -0.5000000000000004
    dx_2_1    dx_def_2_1  1
    dx_2_1    dyn_x_up_2_1_0  1
    dx_2_1    dyn_x_lo_2_1_0  -1
    dx_2_1    dyn_x_up_2_1_1  1
    dx_2_1    dyn_x_lo_2_1_1  -1
    dx_2_1    dyn_x_up_2_1_2  1
    dx_2_1    dyn_x_lo_2_1_2  -1
    dx_2_1    dyn_x_up_2_1_3  1
    dx_2_1    dyn_x_lo_2_1_3  -1
    dx_2_1    dyn_x_up_2_1_4  1
    dx_2_1    dyn_x_lo_2_1_4  -1
    dx_2_1    dyn_x_up_2_1_5  1
    dx_2_1    dyn_x_lo_2_1_5  -1
    dx_2_1    dyn_x_up_2_1_6  1
    dx_2_1    dyn_x_lo_2_1_6  -1
    dx_2_1    dyn_x_up_2_1_7  1
    dx_2_1    dyn_x_lo_2_1_7  -1
    dx_2_1    dyn_x_up_2_1_8  1
    dx_2_1    dyn_x_lo_2_1_8  -1
    dx_2_1    dyn_x_up_2_1_9  1
    dx_2_1    dyn_x_lo_2_1_9  -1
    dx_2_1    dyn_x_up_2_1_10  1
    dx_2_1    dyn_x_lo_2_1_10  -1
    dx_2_1    dyn_x_up_2_1_11  1
    dx_2_1    dyn_x_lo_2_1_11  -1
    dy_2_1    dy_def_2_1  1
    dy_2_1    dyn_y_up_2_1_0  1
    dy_2_1    dyn_y_lo_2_1_0  -1
    dy_2_1    dyn_y_up_2_1_1  1
    dy_2_1    dyn_y_lo_2_1_1  -1
    dy_2_1    dyn_y_up_2_1_2  1
    dy_2_1    dyn_y_lo_2_1_2  -1
    dy_2_1    dyn_y_up_2_1_3  1
    dy_2_1    dyn_y_lo_2_1_3  -1
    dy_2_1    dyn_y_up_2_1_4  1
    dy_2_1    dyn_y_lo_2_1_4  -1
    dy_2_1    dyn_y_up_2_1_5  1
    dy_2_1    dyn_y_lo_2_1_5  -1
    dy_2_1    dyn_y_up_2_1_6  1
    dy_2_1    dyn_y_lo_2_1_6  -1
    dy_2_1    dyn_y_up_2_1_7  1
    dy_2_1    dyn_y_lo_2_1_7  -1
    dy_2_1    dyn_y_up_2_1_8  1
    dy_2_1    dyn_y_lo_2_1_8  -1
    dy_2_1    dyn_y_up_2_1_9  1
    dy_2_1    dyn_y_lo_2_1_9  -1
    dy_2_1    dyn_y_up_2_1_10  1
    dy_2_1    dyn_y_lo_2_1_10  -1
    dy_2_1    dyn_y_up_2_1_11  1
    dy_2_1    dyn_y_lo_2_1_11  -1
    a_2_2     sigma_def_2_2  -8
    a_2_2     speed_update_2_2  -4
    a_2_2     aabs_p_2_2  -1
    a_2_2     aabs_n_2_2  1
    sigma_2_2  sigma_def_2_2  1
    sigma_2_2  dyn_x_up_2_2_0  -1
    sigma_2_2  dyn_x_lo_2_2_0  1
    sigma_2_2  dyn_x_up_2_2_1  -0.8660254037844387
    sigma_2_2  dyn_x_lo_2_2_1  0.8660254037844387
    sigma_2_2  dyn_y_up_2_2_1  -0.49999999999999994
    sigma_2_2  dyn_y_lo_2_2_1  0.49999999999999994
    sigma_2_2  dyn_x_up_2_2_2  -0.5000000000000001
    sigma_2_2  dyn_x_lo_2_2_2  0.5000000000000001
    sigma_2_2  dyn_y_up_2_2_2  -0.8660254037844386
    sigma_2_2  dyn_y_lo_2_2_2  0.8660254037844386
    sigma_2_2  dyn_y_up_2_2_3  -1
    sigma_2_2  dyn_y_lo_2_2_3  1
    sigma_2_2  dyn_x_up_2_2_4  0.4999999999999998
    sigma_2_2  dyn_x_lo_2_2_4  -0.4999999999999998
    sigma_2_2  dyn_y_up_2_2_4  -0.8660254037844387
    sigma_2_2  dyn_y_lo_2_2_4  0.8660254037844387
    sigma_2_2  dyn_x_up_2_2_5  0.8660254037844387
    sigma_2_2  dyn_x_lo_2_2_5  -0.8660254037844387
    sigma_2_2  dyn_y_up_2_2_5  -0.49999999999999994
    sigma_2_2  dyn_y_lo_2_2_5  0.49999999999999994
    sigma_2_2  dyn_x_up_2_2_6  1
    sigma_2_2  dyn_x_lo_2_2_6  -1
    sigma_2_2  dyn_x_up_2_2_7  0.8660254037844388
    sigma_2_2  dyn_x_lo_2_2_7  -0.8660254037844388
    sigma_2_2  dyn_y_up_2_2_7  0.4999999999999997
    sigma_2_2  dyn_y_lo_2_2_7  -0.4999999999999997
    sigma_2_2  dyn_x_up_2_2_8  0.5000000000000004
    sigma_2_2  dyn_x_lo_2_2_8  -0.5000000000000004
    sigma_2_2  dyn_y_up_2_2_8  0.8660254037844384
    sigma_2_2  dyn_y_lo_2_2_8  -0.8660254037844384
    sigma_2_2  dyn_y_up_2_2_9  1
    sigma_2_2  dyn_y_lo_2_2_9  -1
    sigma_2_2  dyn_x_up_2_2_10  -0.5000000000000001
    sigma_2_2  dyn_x_lo_2_2_10  0.5000000000000001
    sigma_2_2  dyn_y_up_2_2_10  0.8660254037844386
    sigma_2_2  dyn_y_lo_2_2_10  -0.8660254037844386
    sigma_2_2  dyn_x_up_2_2_11  -0.8660254037844384
    sigma_2_2  dyn_x_lo_2_2_11  0.8660254037844384
    sigma_2_2  dyn_y_up_2_2_11  0.5000000000000004
    sigma_2_2  dyn_y_lo_2_2_11  -0.5000000000000004
    dx_2_2    dx_def_2_2  1
    dx_2_2    dyn_x_up_2_2_0  1
    dx_2_2    dyn_x_lo_2_2_0  -1
    dx_2_2    dyn_x_up_2_2_1  1
    dx_2_2    dyn_x_lo_2_2_1  -1
    dx_2_2    dyn_x_up_2_2_2  1
    dx_2_2    dyn_x_lo_2_2_2  -1
    dx_2_2    dyn_x_up_2_2_3  1
    dx_2_2    dyn_x_lo_2_2_3  -1
    dx_2_2    dyn_x_up_2_2_4  1
    dx_2_2    dyn_x_lo_2_2_4  -1
    dx_2_2    dyn_x_up_2_2_5  1
    dx_2_2    dyn_x_lo_2_2_5  -1
    dx_2_2    dyn_x_up_2_2_6  1
    dx_2_2    dyn_x_lo_2_2_6  -1
    dx_2_2    dyn_x_up_2_2_7  1
    dx_2_2    dyn_x_lo_2_2_7  -1
    dx_2_2    dyn_x_up_2_2_8  1
    dx_2_2    dyn_x_lo_2_2_8  -1
    dx_2_2    dyn_x_up_2_2_9  1
    dx_2_2    dyn_x_lo_2_2_9  -1
    dx_2_2    dyn_x_up_2_2_10  1
    dx_2_2    dyn_x_lo_2_2_10  -1
    dx_2_2    dyn_x_up_2_2_11  1
    dx_2_2    dyn_x_lo_2_2_11  -1
    dy_2_2    dy_def_2_2  1
    dy_2_2    dyn_y_up_2_2_0  1
    dy_2_2    dyn_y_lo_2_2_0  -1
    dy_2_2    dyn_y_up_2_2_1  1
    dy_2_2    dyn_y_lo_2_2_1  -1
    dy_2_2    dyn_y_up_2_2_2  1
    dy_2_2    dyn_y_lo_2_2_2  -1
    dy_2_2    dyn_y_up_2_2_3  1
    dy_2_2    dyn_y_lo_2_2_3  -1
    dy_2_2    dyn_y_up_2_2_4  1
    dy_2_2    dyn_y_lo_2_2_4  -1
    dy_2_2    dyn_y_up_2_2_5  1
    dy_2_2    dyn_y_lo_2_2_5  -1
    dy_2_2    dyn_y_up_2_2_6  1
    dy_2_2    dyn_y_lo_2_2_6  -1
    dy_2_2    dyn_y_up_2_2_7  1
    dy_2_2    dyn_y_lo_2_2_7  -1
    dy_2_2    dyn_y_up_2_2_8  1
    dy_2_2    dyn_y_lo_2_2_8  -1
    dy_2_2    dyn_y_up_2_2_9  1
    dy_2_2    dyn_y_lo_2_2_9  -1
    dy_2_2    dyn_y_up_2_2_10  1
    dy_2_2    dyn_y_lo_2_2_10  -1
    dy_2_2    dyn_y_up_2_2_11  1
    dy_2_2    dyn_y_lo_2_2_11  -1
    lead_x_0_0  obj       0
    lead_y_0_0  obj       0
    lead_x_0_1  sweep_0_1_1_xp_1  -1
    lead_x_0_1  sweep_0_1_1_xn_1  1
    lead_x_0_1  sweep_0_2_1_xp_1  -1
    lead_x_0_1  sweep_0_2_1_xn_1  1
    lead_y_0_1  sweep_0_1_1_yp_1  -1
    lead_y_0_1  sweep_0_1_1_yn_1  1
    lead_y_0_1  sweep_0_2_1_yp_1  -1
    lead_y_0_1  sweep_0_2_1_yn_1  1
    lead_x_0_2  sweep_0_1_2_xp_1  -1
    lead_x_0_2  sweep_0_1_2_xn_1  1
    lead_x_0_2  sweep_0_2_2_xp_1  -1
    lead_x_0_2  sweep_0_2_2_xn_1  1
    lead_y_0_2  sweep_0_1_2_yp_1  -1
    lead_y_0_2  sweep_0_1_2_yn_1  1
    lead_y_0_2  sweep_0_2_2_yp_1  -1
    lead_y_0_2  sweep_0_2_2_yn_1  1
    lead_x_1_0  cone_dt_1_2_0_6_5  -0.18750000000000006
    lead_y_1_0  cone_dt_1_2_0_6_5  0.3247595264191645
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
    lead_x_1_1  cone_dt_1_2_1_0_0  0.18749999999999997
    lead_x_1_1  cone_dt_1_2_1_0_1  -0.34645482469173255
    lead_x_1_1  cone_dt_1_2_1_0_2  -0.3717918230151789
    lead_x_1_1  cone_dt_1_2_1_0_3  -0.371791823015179
    lead_x_1_1  cone_dt_1_2_1_0_4  -0.3464548246917325
    lead_x_1_1  cone_dt_1_2_1_0_5  0.18749999999999997
    lead_x_1_1  cone_dt_1_2_1_1_1  -0.3717918230151789
    lead_x_1_1  cone_dt_1_2_1_1_2  -0.34645482469173255
    lead_x_1_1  cone_dt_1_2_1_1_3  -0.2975075026092132
    lead_x_1_1  cone_dt_1_2_1_1_4  -0.22828553587827027
    lead_x_1_1  cone_dt_1_2_1_1_5  0.3247595264191645
    lead_x_1_1  cone_dt_1_2_1_2_0  -0.18749999999999997
    lead_x_1_1  cone_dt_1_2_1_2_1  -0.2975075026092132
    lead_x_1_1  cone_dt_1_2_1_2_2  -0.22828553587827027
    lead_x_1_1  cone_dt_1_2_1_2_3  -0.1435062871369087
    lead_x_1_1  cone_dt_1_2_1_2_4  -0.04894732208251945
    lead_x_1_1  cone_dt_1_2_1_2_5  0.375
    lead_x_1_1  cone_dt_1_2_1_3_0  -0.3247595264191645
    lead_x_1_1  cone_dt_1_2_1_3_1  -0.14350628713690866
    lead_x_1_1  cone_dt_1_2_1_3_2  -0.04894732208251927
    lead_x_1_1  cone_dt_1_2_1_3_3  0.048947322082519215
    lead_x_1_1  cone_dt_1_2_1_3_4  0.14350628713690894
    lead_x_1_1  cone_dt_1_2_1_3_5  0.3247595264191644
    lead_x_1_1  cone_dt_1_2_1_4_0  -0.375
    lead_x_1_1  cone_dt_1_2_1_4_1  0.04894732208251926
    lead_x_1_1  cone_dt_1_2_1_4_2  0.1435062871369087
    lead_x_1_1  cone_dt_1_2_1_4_3  0.22828553587827016
    lead_x_1_1  cone_dt_1_2_1_4_4  0.29750750260921316
    lead_x_1_1  cone_dt_1_2_1_4_5  0.1875000000000001
    lead_x_1_1  cone_dt_1_2_1_5_0  -0.3247595264191644
    lead_x_1_1  cone_dt_1_2_1_5_1  0.22828553587827033
    lead_x_1_1  cone_dt_1_2_1_5_2  0.29750750260921316
    lead_x_1_1  cone_dt_1_2_1_5_3  0.34645482469173255
    lead_x_1_1  cone_dt_1_2_1_5_4  0.371791823015179
    lead_x_1_1  cone_dt_1_2_1_6_0  -0.18749999999999997
    lead_x_1_1  cone_dt_1_2_1_6_1  0.34645482469173255
    lead_x_1_1  cone_dt_1_2_1_6_2  0.371791823015179
    lead_x_1_1  cone_dt_1_2_1_6_3  0.3717918230151789
    lead_x_1_1  cone_dt_1_2_1_6_4  0.3464548246917325
    lead_x_1_1  cone_dt_1_2_1_6_5  -0.18750000000000006
    lead_x_1_1  cone_dt_1_2_1_7_1  0.3717918230151789
    lead_x_1_1  cone_dt_1_2_1_7_2  0.3464548246917325
    lead_x_1_1  cone_dt_1_2_1_7_3  0.2975075026092133
    lead_x_1_1  cone_dt_1_2_1_7_4  0.22828553587827033
    lead_x_1_1  cone_dt_1_2_1_7_5  -0.3247595264191644
    lead_x_1_1  cone_dt_1_2_1_8_0  0.18749999999999992
    lead_x_1_1  cone_dt_1_2_1_8_1  0.2975075026092133
    lead_x_1_1  cone_dt_1_2_1_8_2  0.22828553587827033
    lead_x_1_1  cone_dt_1_2_1_8_3  0.14350628713690872
    lead_x_1_1  cone_dt_1_2_1_8_4  0.04894732208251932
    lead_x_1_1  cone_dt_1_2_1_8_5  -0.375
    lead_x_1_1  cone_dt_1_2_1_9_0  0.3247595264191644
    lead_x_1_1  cone_dt_1_2_1_9_1  0.14350628713690874
    lead_x_1_1  cone_dt_1_2_1_9_2  0.04894732208251959
    lead_x_1_1  cone_dt_1_2_1_9_3  -0.0489473220825193
    lead_x_1_1  cone_dt_1_2_1_9_4  -0.14350628713690833
    lead_x_1_1  cone_dt_1_2_1_9_5  -0.3247595264191646
    lead_x_1_1  cone_dt_1_2_1_10_0  0.375
    lead_x_1_1  cone_dt_1_2_1_10_1  -0.0489473220825193
    lead_x_1_1  cone_dt_1_2_1_10_2  -0.14350628713690852
    lead_x_1_1  cone_dt_1_2_1_10_3  -0.22828553587827022
    lead_x_1_1  cone_dt_1_2_1_10_4  -0.29750750260921305
    lead_x_1_1  cone_dt_1_2_1_10_5  -0.18750000000000017
    lead_x_1_1  cone_dt_1_2_1_11_0  0.3247595264191646
    lead_x_1_1  cone_dt_1_2_1_11_1  -0.22828553587826994
    lead_x_1_1  cone_dt_1_2_1_11_2  -0.297507502609213
    lead_x_1_1  cone_dt_1_2_1_11_3  -0.3464548246917325
    lead_x_1_1  cone_dt_1_2_1_11_4  -0.3717918230151789
    lead_x_1_1  los_dt_0_1_0_1_6_1  0.375
    lead_x_1_1  los_dt_0_1_0_1_7_1  0.32475952641916456
    lead_x_1_1  los_dt_0_1_0_1_8_1  0.18750000000000017
    lead_x_1_1  los_dt_1_2_0_1_0_0  -0.375
    lead_x_1_1  los_dt_1_2_0_1_1_0  -0.3247595264191645
    lead_x_1_1  los_dt_1_2_0_1_2_0  -0.18750000000000006
    lead_x_1_1  los_dt_1_2_0_1_4_0  0.18749999999999992
    lead_x_1_1  los_dt_1_2_0_1_5_0  0.3247595264191645
    lead_x_1_1  los_dt_1_2_0_1_6_0  0.375
    lead_x_1_1  los_dt_1_2_0_1_7_0  0.32475952641916456
    lead_x_1_1  los_dt_1_2_0_1_8_0  0.18750000000000017
    lead_x_1_1  los_dt_1_2_0_1_10_0  -0.18750000000000006
    lead_x_1_1  los_dt_1_2_0_1_11_0  -0.3247595264191644
    lead_x_1_1  los_dt_0_1_1_1_0_1  -0.375
    lead_x_1_1  los_dt_0_1_1_1_1_1  -0.3247595264191645
    lead_x_1_1  los_dt_0_1_1_1_2_1  -0.18750000000000006
    lead_x_1_1  los_dt_0_1_1_1_4_1  0.18749999999999992
    lead_x_1_1  los_dt_0_1_1_1_11_1  -0.3247595264191644
    lead_x_1_1  los_dt_1_2_1_1_0_0  -0.375
    lead_x_1_1  los_dt_1_2_1_1_1_0  -0.3247595264191645
    lead_x_1_1  los_dt_1_2_1_1_2_0  -0.18750000000000006
    lead_x_1_1  los_dt_1_2_1_1_4_0  0.18749999999999992
    lead_x_1_1  los_dt_1_2_1_1_5_0  0.3247595264191645
    lead_x_1_1  los_dt_1_2_1_1_6_0  0.375
    lead_x_1_1  los_dt_1_2_1_1_7_0  0.32475952641916456
    lead_x_1_1  los_dt_1_2_1_1_8_0  0.18750000000000017
    lead_x_1_1  los_dt_1_2_1_1_10_0  -0.18750000000000006
    lead_x_1_1  los_dt_1_2_1_1_11_0  -0.3247595264191644
    lead_x_1_1  los_dt_0_1_2_1_0_1  -0.375
    lead_x_1_1  los_dt_0_1_2_1_1_1  -0.3247595264191645
    lead_x_1_1  los_dt_0_1_2_1_2_1  -0.18750000000000006
    lead_x_1_1  los_dt_0_1_2_1_10_1  -0.18750000000000006
    lead_x_1_1  los_dt_0_1_2_1_11_1  -0.3247595264191644
    lead_x_1_1  los_dt_0_1_2_1_13_1  -0.3668811386696029
    lead_x_1_1  los_dt_1_2_2_1_0_0  -0.375
    lead_x_1_1  los_dt_1_2_2_1_1_0  -0.3247595264191645
    lead_x_1_1  los_dt_1_2_2_1_2_0  -0.18750000000000006
    lead_x_1_1  los_dt_1_2_2_1_5_0  0.3247595264191645
    lead_x_1_1  los_dt_1_2_2_1_6_0  0.375
    lead_x_1_1  los_dt_1_2_2_1_7_0  0.32475952641916456
    lead_x_1_1  los_dt_1_2_2_1_8_0  0.18750000000000017
    lead_x_1_1  los_dt_1_2_2_1_10_0  -0.18750000000000006
    lead_x_1_1  los_dt_1_2_2_1_11_0  -0.3247595264191644
    lead_x_1_1  los_dt_1_2_2_1_12_0  0.058112913316954534
    lead_x_1_1  los_dt_1_2_2_1_13_0  -0.3668811386696029
    lead_x_1_1  los_dt_1_2_2_1_14_0  -0.09436269441185675
    lead_x_1_1  los_dt_1_2_2_1_15_0  0.3669561693700309
    lead_x_1_1  sweep_0_1_1_xp_1  1
    lead_x_1_1  sweep_0_1_1_xn_1  -1
    lead_x_1_1  sweep_1_2_1_xp_1  -1
    lead_x_1_1  sweep_1_2_1_xn_1  1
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
    lead_y_1_1  cone_dt_1_2_1_0_0  0.3247595264191645
    lead_y_1_1  cone_dt_1_2_1_0_1  0.14350628713690866
    lead_y_1_1  cone_dt_1_2_1_0_2  0.04894732208251924
    lead_y_1_1  cone_dt_1_2_1_0_3  -0.04894732208251924
    lead_y_1_1  cone_dt_1_2_1_0_4  -0.1435062871369087
    lead_y_1_1  cone_dt_1_2_1_0_5  -0.3247595264191645
    lead_y_1_1  cone_dt_1_2_1_1_0  0.375
    lead_y_1_1  cone_dt_1_2_1_1_1  -0.04894732208251924
    lead_y_1_1  cone_dt_1_2_1_1_2  -0.14350628713690866
    lead_y_1_1  cone_dt_1_2_1_1_3  -0.22828553587827027
    lead_y_1_1  cone_dt_1_2_1_1_4  -0.2975075026092132
    lead_y_1_1  cone_dt_1_2_1_1_5  -0.18750000000000006
    lead_y_1_1  cone_dt_1_2_1_2_0  0.3247595264191645
    lead_y_1_1  cone_dt_1_2_1_2_1  -0.22828553587827027
    lead_y_1_1  cone_dt_1_2_1_2_2  -0.2975075026092132
    lead_y_1_1  cone_dt_1_2_1_2_3  -0.3464548246917325
    lead_y_1_1  cone_dt_1_2_1_2_4  -0.3717918230151789
    lead_y_1_1  cone_dt_1_2_1_3_0  0.18749999999999997
    lead_y_1_1  cone_dt_1_2_1_3_1  -0.34645482469173255
    lead_y_1_1  cone_dt_1_2_1_3_2  -0.3717918230151789
    lead_y_1_1  cone_dt_1_2_1_3_3  -0.3717918230151789
    lead_y_1_1  cone_dt_1_2_1_3_4  -0.3464548246917324
    lead_y_1_1  cone_dt_1_2_1_3_5  0.18750000000000008
    lead_y_1_1  cone_dt_1_2_1_4_1  -0.3717918230151789
    lead_y_1_1  cone_dt_1_2_1_4_2  -0.3464548246917325
    lead_y_1_1  cone_dt_1_2_1_4_3  -0.2975075026092132
    lead_y_1_1  cone_dt_1_2_1_4_4  -0.22828553587827025
    lead_y_1_1  cone_dt_1_2_1_4_5  0.3247595264191644
    lead_y_1_1  cone_dt_1_2_1_5_0  -0.18750000000000008
    lead_y_1_1  cone_dt_1_2_1_5_1  -0.2975075026092131
    lead_y_1_1  cone_dt_1_2_1_5_2  -0.22828553587827025
    lead_y_1_1  cone_dt_1_2_1_5_3  -0.14350628713690855
    lead_y_1_1  cone_dt_1_2_1_5_4  -0.04894732208251932
    lead_y_1_1  cone_dt_1_2_1_5_5  0.375
    lead_y_1_1  cone_dt_1_2_1_6_0  -0.3247595264191645
    lead_y_1_1  cone_dt_1_2_1_6_1  -0.14350628713690855
    lead_y_1_1  cone_dt_1_2_1_6_2  -0.04894732208251932
    lead_y_1_1  cone_dt_1_2_1_6_3  0.048947322082519215
    lead_y_1_1  cone_dt_1_2_1_6_4  0.14350628713690883
    lead_y_1_1  cone_dt_1_2_1_6_5  0.3247595264191645
    lead_y_1_1  cone_dt_1_2_1_7_0  -0.375
    lead_y_1_1  cone_dt_1_2_1_7_1  0.048947322082519215
    lead_y_1_1  cone_dt_1_2_1_7_2  0.14350628713690874
    lead_y_1_1  cone_dt_1_2_1_7_3  0.22828553587827008
    lead_y_1_1  cone_dt_1_2_1_7_4  0.2975075026092131
    lead_y_1_1  cone_dt_1_2_1_7_5  0.18750000000000017
    lead_y_1_1  cone_dt_1_2_1_8_0  -0.3247595264191645
    lead_y_1_1  cone_dt_1_2_1_8_1  0.22828553587827008
    lead_y_1_1  cone_dt_1_2_1_8_2  0.2975075026092131
    lead_y_1_1  cone_dt_1_2_1_8_3  0.3464548246917325
    lead_y_1_1  cone_dt_1_2_1_8_4  0.371791823015179
    lead_y_1_1  cone_dt_1_2_1_9_0  -0.18750000000000017
    lead_y_1_1  cone_dt_1_2_1_9_1  0.3464548246917325
    lead_y_1_1  cone_dt_1_2_1_9_2  0.3717918230151789
    lead_y_1_1  cone_dt_1_2_1_9_3  0.3717918230151789
    lead_y_1_1  cone_dt_1_2_1_9_4  0.34645482469173267
    lead_y_1_1  cone_dt_1_2_1_9_5  -0.18749999999999978
    lead_y_1_1  cone_dt_1_2_1_10_1  0.3717918230151789
    lead_y_1_1  cone_dt_1_2_1_10_2  0.34645482469173255
    lead_y_1_1  cone_dt_1_2_1_10_3  0.2975075026092132
    lead_y_1_1  cone_dt_1_2_1_10_4  0.2282855358782704
    lead_y_1_1  cone_dt_1_2_1_10_5  -0.3247595264191644
    lead_y_1_1  cone_dt_1_2_1_11_0  0.18749999999999978
    lead_y_1_1  cone_dt_1_2_1_11_1  0.2975075026092134
    lead_y_1_1  cone_dt_1_2_1_11_2  0.22828553587827044
    lead_y_1_1  cone_dt_1_2_1_11_3  0.14350628713690883
    lead_y_1_1  cone_dt_1_2_1_11_4  0.048947322082519756
    lead_y_1_1  cone_dt_1_2_1_11_5  -0.375
    lead_y_1_1  los_dt_0_1_0_1_7_1  0.1874999999999999
    lead_y_1_1  los_dt_0_1_0_1_8_1  0.3247595264191644
    lead_y_1_1  los_dt_1_2_0_1_1_0  -0.18749999999999997
    lead_y_1_1  los_dt_1_2_0_1_2_0  -0.3247595264191645
    lead_y_1_1  los_dt_1_2_0_1_4_0  -0.3247595264191645
    lead_y_1_1  los_dt_1_2_0_1_5_0  -0.18749999999999997
    lead_y_1_1  los_dt_1_2_0_1_7_0  0.1874999999999999
    lead_y_1_1  los_dt_1_2_0_1_8_0  0.3247595264191644
    lead_y_1_1  los_dt_1_2_0_1_9_0  0.375
    lead_y_1_1  los_dt_1_2_0_1_10_0  0.3247595264191645
    lead_y_1_1  los_dt_1_2_0_1_11_0  0.18750000000000017
    lead_y_1_1  los_dt_0_1_1_1_1_1  -0.18749999999999997
    lead_y_1_1  los_dt_0_1_1_1_2_1  -0.3247595264191645
    lead_y_1_1  los_dt_0_1_1_1_3_1  -0.375
    lead_y_1_1  los_dt_0_1_1_1_4_1  -0.3247595264191645
    lead_y_1_1  los_dt_0_1_1_1_11_1  0.18750000000000017
    lead_y_1_1  los_dt_1_2_1_1_1_0  -0.18749999999999997
    lead_y_1_1  los_dt_1_2_1_1_2_0  -0.3247595264191645
    lead_y_1_1  los_dt_1_2_1_1_3_0  -0.375
    lead_y_1_1  los_dt_1_2_1_1_4_0  -0.3247595264191645
    lead_y_1_1  los_dt_1_2_1_1_5_0  -0.18749999999999997
    lead_y_1_1  los_dt_1_2_1_1_7_0  0.1874999999999999
    lead_y_1_1  los_dt_1_2_1_1_8_0  0.3247595264191644
    lead_y_1_1  los_dt_1_2_1_1_9_0  0.375
    lead_y_1_1  los_dt_1_2_1_1_10_0  0.3247595264191645
    lead_y_1_1  los_dt_1_2_1_1_11_0  0.18750000000000017
    lead_y_1_1  los_dt_0_1_2_1_1_1  -0.18749999999999997
    lead_y_1_1  los_dt_0_1_2_1_2_1  -0.3247595264191645
    lead_y_1_1  los_dt_0_1_2_1_9_1  0.375
    lead_y_1_1  los_dt_0_1_2_1_10_1  0.3247595264191645
    lead_y_1_1  los_dt_0_1_2_1_11_1  0.18750000000000017
    lead_y_1_1  los_dt_0_1_2_1_13_1  0.07760947164164675
    lead_y_1_1  los_dt_1_2_2_1_1_0  -0.18749999999999997
    lead_y_1_1  los_dt_1_2_2_1_2_0  -0.3247595264191645
    lead_y_1_1  los_dt_1_2_2_1_5_0  -0.18749999999999997
    lead_y_1_1  los_dt_1_2_2_1_7_0  0.1874999999999999
    lead_y_1_1  los_dt_1_2_2_1_8_0  0.3247595264191644
    lead_y_1_1  los_dt_1_2_2_1_9_0  0.375
    lead_y_1_1  los_dt_1_2_2_1_10_0  0.3247595264191645
    lead_y_1_1  los_dt_1_2_2_1_11_0  0.18750000000000017
    lead_y_1_1  los_dt_1_2_2_1_12_0  0.37046982239558485
    lead_y_1_1  los_dt_1_2_2_1_13_0  0.07760947164164675
    lead_y_1_1  los_dt_1_2_2_1_14_0  -0.36293344004560196
    lead_y_1_1  los_dt_1_2_2_1_15_0  -0.07725393039369068
    lead_y_1_1  sweep_0_1_1_yp_1  1
    lead_y_1_1  sweep_0_1_1_yn_1  -1
    lead_y_1_1  sweep_1_2_1_yp_1  -1
    lead_y_1_1  sweep_1_2_1_yn_1  1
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
    lead_x_1_2  cone_dt_1_2_2_0_0  0.18749999999999997
    lead_x_1_2  cone_dt_1_2_2_0_1  -0.34645482469173255
    lead_x_1_2  cone_dt_1_2_2_0_2  -0.3717918230151789
    lead_x_1_2  cone_dt_1_2_2_0_3  -0.371791823015179
    lead_x_1_2  cone_dt_1_2_2_0_4  -0.3464548246917325
    lead_x_1_2  cone_dt_1_2_2_0_5  0.18749999999999997
    lead_x_1_2  cone_dt_1_2_2_1_1  -0.3717918230151789
    lead_x_1_2  cone_dt_1_2_2_1_2  -0.34645482469173255
    lead_x_1_2  cone_dt_1_2_2_1_3  -0.2975075026092132
    lead_x_1_2  cone_dt_1_2_2_1_4  -0.22828553587827027
    lead_x_1_2  cone_dt_1_2_2_1_5  0.3247595264191645
    lead_x_1_2  cone_dt_1_2_2_2_0  -0.18749999999999997
    lead_x_1_2  cone_dt_1_2_2_2_1  -0.2975075026092132
    lead_x_1_2  cone_dt_1_2_2_2_2  -0.22828553587827027
    lead_x_1_2  cone_dt_1_2_2_2_3  -0.1435062871369087
    lead_x_1_2  cone_dt_1_2_2_2_4  -0.04894732208251945
    lead_x_1_2  cone_dt_1_2_2_2_5  0.375
    lead_x_1_2  cone_dt_1_2_2_3_0  -0.3247595264191645
    lead_x_1_2  cone_dt_1_2_2_3_1  -0.14350628713690866
    lead_x_1_2  cone_dt_1_2_2_3_2  -0.04894732208251927
    lead_x_1_2  cone_dt_1_2_2_3_3  0.048947322082519215
    lead_x_1_2  cone_dt_1_2_2_3_4  0.14350628713690894
    lead_x_1_2  cone_dt_1_2_2_3_5  0.3247595264191644
    lead_x_1_2  cone_dt_1_2_2_4_0  -0.375
    lead_x_1_2  cone_dt_1_2_2_4_1  0.04894732208251926
    lead_x_1_2  cone_dt_1_2_2_4_2  0.1435062871369087
    lead_x_1_2  cone_dt_1_2_2_4_3  0.22828553587827016
    lead_x_1_2  cone_dt_1_2_2_4_4  0.29750750260921316
    lead_x_1_2  cone_dt_1_2_2_4_5  0.1875000000000001
    lead_x_1_2  cone_dt_1_2_2_5_0  -0.3247595264191644
    lead_x_1_2  cone_dt_1_2_2_5_1  0.22828553587827033
    lead_x_1_2  cone_dt_1_2_2_5_2  0.29750750260921316
    lead_x_1_2  cone_dt_1_2_2_5_3  0.34645482469173255
    lead_x_1_2  cone_dt_1_2_2_5_4  0.371791823015179
    lead_x_1_2  cone_dt_1_2_2_6_0  -0.18749999999999997
    lead_x_1_2  cone_dt_1_2_2_6_1  0.34645482469173255
    lead_x_1_2  cone_dt_1_2_2_6_2  0.371791823015179
    lead_x_1_2  cone_dt_1_2_2_6_3  0.3717918230151789
    lead_x_1_2  cone_dt_1_2_2_6_4  0.3464548246917325
    lead_x_1_2  cone_dt_1_2_2_6_5  -0.18750000000000006
    lead_x_1_2  cone_dt_1_2_2_7_1  0.3717918230151789
    lead_x_1_2  cone_dt_1_2_2_7_2  0.3464548246917325
    lead_x_1_2  cone_dt_1_2_2_7_3  0.2975075026092133
    lead_x_1_2  cone_dt_1_2_2_7_4  0.22828553587827033
    lead_x_1_2  cone_dt_1_2_2_7_5  -0.3247595264191644
    lead_x_1_2  cone_dt_1_2_2_8_0  0.18749999999999992
    lead_x_1_2  cone_dt_1_2_2_8_1  0.2975075026092133
    lead_x_1_2  cone_dt_1_2_2_8_2  0.22828553587827033
    lead_x_1_2  cone_dt_1_2_2_8_3  0.14350628713690872
    lead_x_1_2  cone_dt_1_2_2_8_4  0.04894732208251932
    lead_x_1_2  cone_dt_1_2_2_8_5  -0.375
    lead_x_1_2  cone_dt_1_2_2_9_0  0.3247595264191644
    lead_x_1_2  cone_dt_1_2_2_9_1  0.14350628713690874
    lead_x_1_2  cone_dt_1_2_2_9_2  0.04894732208251959
    lead_x_1_2  cone_dt_1_2_2_9_3  -0.0489473220825193
    lead_x_1_2  cone_dt_1_2_2_9_4  -0.14350628713690833
    lead_x_1_2  cone_dt_1_2_2_9_5  -0.3247595264191646
    lead_x_1_2  cone_dt_1_2_2_10_0  0.375
    lead_x_1_2  cone_dt_1_2_2_10_1  -0.0489473220825193
    lead_x_1_2  cone_dt_1_2_2_10_2  -0.14350628713690852
    lead_x_1_2  cone_dt_1_2_2_10_3  -0.22828553587827022
    lead_x_1_2  cone_dt_1_2_2_10_4  -0.29750750260921305
    lead_x_1_2  cone_dt_1_2_2_10_5  -0.18750000000000017
    lead_x_1_2  cone_dt_1_2_2_11_0  0.3247595264191646
    lead_x_1_2  cone_dt_1_2_2_11_1  -0.22828553587826994
    lead_x_1_2  cone_dt_1_2_2_11_2  -0.297507502609213
    lead_x_1_2  cone_dt_1_2_2_11_3  -0.3464548246917325
    lead_x_1_2  cone_dt_1_2_2_11_4  -0.3717918230151789
    lead_x_1_2  los_dt_0_1_0_2_6_1  0.375
    lead_x_1_2  los_dt_0_1_0_2_7_1  0.32475952641916456
    lead_x_1_2  los_dt_0_1_0_2_8_1  0.18750000000000017
    lead_x_1_2  los_dt_1_2_0_2_0_0  -0.375
    lead_x_1_2  los_dt_1_2_0_2_1_0  -0.3247595264191645
    lead_x_1_2  los_dt_1_2_0_2_2_0  -0.18750000000000006
    lead_x_1_2  los_dt_1_2_0_2_4_0  0.18749999999999992
    lead_x_1_2  los_dt_1_2_0_2_5_0  0.3247595264191645
    lead_x_1_2  los_dt_1_2_0_2_6_0  0.375
    lead_x_1_2  los_dt_1_2_0_2_7_0  0.32475952641916456
    lead_x_1_2  los_dt_1_2_0_2_8_0  0.18750000000000017
    lead_x_1_2  los_dt_1_2_0_2_10_0  -0.18750000000000006
    lead_x_1_2  los_dt_1_2_0_2_11_0  -0.3247595264191644
    lead_x_1_2  los_dt_0_1_1_2_0_1  -0.375
    lead_x_1_2  los_dt_0_1_1_2_1_1  -0.3247595264191645
    lead_x_1_2  los_dt_0_1_1_2_2_1  -0.18750000000000006
    lead_x_1_2  los_dt_0_1_1_2_4_1  0.18749999999999992
    lead_x_1_2  los_dt_0_1_1_2_11_1  -0.3247595264191644
    lead_x_1_2  los_dt_1_2_1_2_0_0  -0.375
    lead_x_1_2  los_dt_1_2_1_2_1_0  -0.3247595264191645
    lead_x_1_2  los_dt_1_2_1_2_2_0  -0.18750000000000006
    lead_x_1_2  los_dt_1_2_1_2_4_0  0.18749999999999992
    lead_x_1_2  los_dt_1_2_1_2_5_0  0.3247595264191645
    lead_x_1_2  los_dt_1_2_1_2_6_0  0.375
    lead_x_1_2  los_dt_1_2_1_2_7_0  0.32475952641916456
    lead_x_1_2  los_dt_1_2_1_2_8_0  0.18750000000000017
    lead_x_1_2  los_dt_1_2_1_2_10_0  -0.18750000000000006
    lead_x_1_2  los_dt_1_2_1_2_11_0  -0.3247595264191644
    lead_x_1_2  los_dt_0_1_2_2_0_1  -0.375
    lead_x_1_2  los_dt_0_1_2_2_1_1  -0.3247595264191645
    lead_x_1_2  los_dt_0_1_2_2_2_1  -0.18750000000000006
    lead_x_1_2  los_dt_0_1_2_2_10_1  -0.18750000000000006
    lead_x_1_2  los_dt_0_1_2_2_11_1  -0.3247595264191644
    lead_x_1_2  los_dt_0_1_2_2_13_1  -0.3668811386696029
    lead_x_1_2  los_dt_1_2_2_2_0_0  -0.375
    lead_x_1_2  los_dt_1_2_2_2_1_0  -0.3247595264191645
    lead_x_1_2  los_dt_1_2_2_2_2_0  -0.18750000000000006
    lead_x_1_2  los_dt_1_2_2_2_5_0  0.3247595264191645
    lead_x_1_2  los_dt_1_2_2_2_6_0  0.375
    lead_x_1_2  los_dt_1_2_2_2_7_0  0.32475952641916456
    lead_x_1_2  los_dt_1_2_2_2_8_0  0.18750000000000017
    lead_x_1_2  los_dt_1_2_2_2_10_0  -0.18750000000000006
    lead_x_1_2  los_dt_1_2_2_2_11_0  -0.3247595264191644
    lead_x_1_2  los_dt_1_2_2_2_12_0  0.058112913316954534
    lead_x_1_2  los_dt_1_2_2_2_13_0  -0.3668811386696029
    lead_x_1_2  los_dt_1_2_2_2_14_0  -0.09436269441185675
    lead_x_1_2  los_dt_1_2_2_2_15_0  0.3669561693700309
    lead_x_1_2  sweep_0_1_2_xp_1  1
    lead_x_1_2  sweep_0_1_2_xn_1  -1
    lead_x_1_2  sweep_1_2_2_xp_1  -1
    lead_x_1_2  sweep_1_2_2_xn_1  1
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
    lead_y_1_2  cone_dt_1_2_2_0_0  0.3247595264191645
    lead_y_1_2  cone_dt_1_2_2_0_1  0.14350628713690866
    lead_y_1_2  cone_dt_1_2_2_0_2  0.04894732208251924
    lead_y_1_2  cone_dt_1_2_2_0_3  -0.04894732208251924
    lead_y_1_2  cone_dt_1_2_2_0_4  -0.1435062871369087
    lead_y_1_2  cone_dt_1_2_2_0_5  -0.3247595264191645
    lead_y_1_2  cone_dt_1_2_2_1_0  0.375
    lead_y_1_2  cone_dt_1_2_2_1_1  -0.04894732208251924
    lead_y_1_2  cone_dt_1_2_2_1_2  -0.14350628713690866
    lead_y_1_2  cone_dt_1_2_2_1_3  -0.22828553587827027
    lead_y_1_2  cone_dt_1_2_2_1_4  -0.2975075026092132
    lead_y_1_2  cone_dt_1_2_2_1_5  -0.18750000000000006
    lead_y_1_2  cone_dt_1_2_2_2_0  0.3247595264191645
    lead_y_1_2  cone_dt_1_2_2_2_1  -0.22828553587827027
    lead_y_1_2  cone_dt_1_2_2_2_2  -0.2975075026092132
    lead_y_1_2  cone_dt_1_2_2_2_3  -0.3464548246917325
    lead_y_1_2  cone_dt_1_2_2_2_4  -0.3717918230151789
    lead_y_1_2  cone_dt_1_2_2_3_0  0.18749999999999997
    lead_y_1_2  cone_dt_1_2_2_3_1  -0.34645482469173255
    lead_y_1_2  cone_dt_1_2_2_3_2  -0.3717918230151789
    lead_y_1_2  cone_dt_1_2_2_3_3  -0.3717918230151789
    lead_y_1_2  cone_dt_1_2_2_3_4  -0.3464548246917324
    lead_y_1_2  cone_dt_1_2_2_3_5  0.18750000000000008
    lead_y_1_2  cone_dt_1_2_2_4_1  -0.3717918230151789
    lead_y_1_2  cone_dt_1_2_2_4_2  -0.3464548246917325
    lead_y_1_2  cone_dt_1_2_2_4_3  -0.2975075026092132
    lead_y_1_2  cone_dt_1_2_2_4_4  -0.22828553587827025
    lead_y_1_2  cone_dt_1_2_2_4_5  0.3247595264191644
    lead_y_1_2  cone_dt_1_2_2_5_0  -0.18750000000000008
    lead_y_1_2  cone_dt_1_2_2_5_1  -0.2975075026092131
    lead_y_1_2  cone_dt_1_2_2_5_2  -0.22828553587827025
    lead_y_1_2  cone_dt_1_2_2_5_3  -0.14350628713690855
    lead_y_1_2  cone_dt_1_2_2_5_4  -0.04894732208251932
    lead_y_1_2  cone_dt_1_2_2_5_5  0.375
    lead_y_1_2  cone_dt_1_2_2_6_0  -0.3247595264191645
    lead_y_1_2  cone_dt_1_2_2_6_1  -0.14350628713690855
    lead_y_1_2  cone_dt_1_2_2_6_2  -0.04894732208251932
    lead_y_1_2  cone_dt_1_2_2_6_3  0.048947322082519215
    lead_y_1_2  cone_dt_1_2_2_6_4  0.14350628713690883
    lead_y_1_2  cone_dt_1_2_2_6_5  0.3247595264191645
    lead_y_1_2  cone_dt_1_2_2_7_0  -0.375
    lead_y_1_2  cone_dt_1_2_2_7_1  0.048947322082519215
    lead_y_1_2  cone_dt_1_2_2_7_2  0.14350628713690874
    lead_y_1_2  cone_dt_1_2_2_7_3  0.22828553587827008
    lead_y_1_2  cone_dt_1_2_2_7_4  0.2975075026092131
    lead_y_1_2  cone_dt_1_2_2_7_5  0.18750000000000017
    lead_y_1_2  cone_dt_1_2_2_8_0  -0.3247595264191645
    lead_y_1_2  cone_dt_1_2_2_8_1  0.22828553587827008
    lead_y_1_2  cone_dt_1_2_2_8_2  0.2975075026092131
    lead_y_1_2  cone_dt_1_2_2_8_3  0.3464548246917325
    lead_y_1_2  cone_dt_1_2_2_8_4  0.371791823015179
    lead_y_1_2  cone_dt_1_2_2_9_0  -0.18750000000000017
    lead_y_1_2  cone_dt_1_2_2_9_1  0.3464548246917325
    lead_y_1_2  cone_dt_1_2_2_9_2  0.3717918230151789
    lead_y_1_2  cone_dt_1_2_2_9_3  0.3717918230151789
    lead_y_1_2  cone_dt_1_2_2_9_4  0.34645482469173267
    lead_y_1_2  cone_dt_1_2_2_9_5  -0.18749999999999978
    lead_y_1_2  cone_dt_1_2_2_10_1  0.3717918230151789
    lead_y_1_2  cone_dt_1_2_2_10_2  0.34645482469173255
    lead_y_1_2  cone_dt_1_2_2_10_3  0.2975075026092132
    lead_y_1_2  cone_dt_1_2_2_10_4  0.2282855358782704
    lead_y_1_2  cone_dt_1_2_2_10_5  -0.3247595264191644
    lead_y_1_2  cone_dt_1_2_2_11_0  0.18749999999999978
    lead_y_1_2  cone_dt_1_2_2_11_1  0.2975075026092134
    lead_y_1_2  cone_dt_1_2_2_11_2  0.22828553587827044
    lead_y_1_2  cone_dt_1_2_2_11_3  0.14350628713690883
    lead_y_1_2  cone_dt_1_2_2_11_4  0.048947322082519756
    lead_y_1_2  cone_dt_1_2_2_11_5  -0.375
    lead_y_1_2  los_dt_0_1_0_2_7_1  0.1874999999999999
    lead_y_1_2  los_dt_0_1_0_2_8_1  0.3247595264191644
    lead_y_1_2  los_dt_1_2_0_2_1_0  -0.18749999999999997
    lead_y_1_2  los_dt_1_2_0_2_2_0  -0.3247595264191645
    lead_y_1_2  los_dt_1_2_0_2_4_0  -0.3247595264191645
    lead_y_1_2  los_dt_1_2_0_2_5_0  -0.18749999999999997
    lead_y_1_2  los_dt_1_2_0_2_7_0  0.1874999999999999
    lead_y_1_2  los_dt_1_2_0_2_8_0  0.3247595264191644
    lead_y_1_2  los_dt_1_2_0_2_9_0  0.375
    lead_y_1_2  los_dt_1_2_0_2_10_0  0.3247595264191645
    lead_y_1_2  los_dt_1_2_0_2_11_0  0.18750000000000017
    lead_y_1_2  los_dt_0_1_1_2_1_1  -0.18749999999999997
    lead_y_1_2  los_dt_0_1_1_2_2_1  -0.3247595264191645
    lead_y_1_2  los_dt_0_1_1_2_3_1  -0.375
    lead_y_1_2  los_dt_0_1_1_2_4_1  -0.3247595264191645
    lead_y_1_2  los_dt_0_1_1_2_11_1  0.18750000000000017
    lead_y_1_2  los_dt_1_2_1_2_1_0  -0.18749999999999997
    lead_y_1_2  los_dt_1_2_1_2_2_0  -0.3247595264191645
    lead_y_1_2  los_dt_1_2_1_2_3_0  -0.375
    lead_y_1_2  los_dt_1_2_1_2_4_0  -0.3247595264191645
    lead_y_1_2  los_dt_1_2_1_2_5_0  -0.18749999999999997
    lead_y_1_2  los_dt_1_2_1_2_7_0  0.1874999999999999
    lead_y_1_2  los_dt_1_2_1_2_8_0  0.3247595264191644
    lead_y_1_2  los_dt_1_2_1_2_9_0  0.375
    lead_y_1_2  los_dt_1_2_1_2_10_0  0.3247595264191645
    lead_y_1_2  los_dt_1_2_1_2_11_0  0.18750000000000017
    lead_y_1_2  los_dt_0_1_2_2_1_1  -0.18749999999999997
    lead_y_1_2  los_dt_0_1_2_2_2_1  -0.3247595264191645
    lead_y_1_2  los_dt_0_1_2_2_9_1  0.375
    lead_y_1_2  los_dt_0_1_2_2_10_1  0.3247595264191645
    lead_y_1_2  los_dt_0_1_2_2_11_1  0.18750000000000017
    lead_y_1_2  los_dt_0_1_2_2_13_1  0.07760947164164675
    lead_y_1_2  los_dt_1_2_2_2_1_0  -0.18749999999999997
    lead_y_1_2  los_dt_1_2_2_2_2_0  -0.3247595264191645
    lead_y_1_2  los_dt_1_2_2_2_5_0  -0.18749999999999997
    lead_y_1_2  los_dt_1_2_2_2_7_0  0.1874999999999999
    lead_y_1_2  los_dt_1_2_2_2_8_0  0.3247595264191644
    lead_y_1_2  los_dt_1_2_2_2_9_0  0.375
    lead_y_1_2  los_dt_1_2_2_2_10_0  0.3247595264191645
    lead_y_1_2  los_dt_1_2_2_2_11_0  0.18750000000000017
    lead_y_1_2  los_dt_1_2_2_2_12_0  0.37046982239558485
    lead_y_1_2  los_dt_1_2_2_2_13_0  0.07760947164164675
    lead_y_1_2  los_dt_1_2_2_2_14_0  -0.36293344004560196
    lead_y_1_2  los_dt_1_2_2_2_15_0  -0.07725393039369068
    lead_y_1_2  sweep_0_1_2_yp_1  1
    lead_y_1_2  sweep_0_1_2_yn_1  -1
    lead_y_1_2  sweep_1_2_2_yp_1  -1
    lead_y_1_2  sweep_1_2_2_yn_1  1
    lead_x_2_0  cone_dt_1_2_0_6_5  0.18750000000000006
    lead_y_2_0  cone_dt_1_2_0_6_5  -0.3247595264191645
    lead_x_2_1  lead_x_up_2_1_0  1
    lead_x_2_1  lead_x_lo_2_1_0  -1
    lead_x_2_1  lead_x_up_2_1_1  1
    lead_x_2_1  lead_x_lo_2_1_1  -1
    lead_x_2_1  lead_x_up_2_1_2  1
    lead_x_2_1  lead_x_lo_2_1_2  -1
    lead_x_2_1  lead_x_up_2_1_3  1
    lead_x_2_1  lead_x_lo_2_1_3  -1
    lead_x_2_1  lead_x_up_2_1_4  1
    lead_x_2_1  lead_x_lo_2_1_4  -1
    lead_x_2_1  lead_x_up_2_1_5  1
    lead_x_2_1  lead_x_lo_2_1_5  -1
    lead_x_2_1  lead_x_up_2_1_6  1
    lead_x_2_1  lead_x_lo_2_1_6  -1
    lead_x_2_1  lead_x_up_2_1_7  1
    lead_x_2_1  lead_x_lo_2_1_7  -1
    lead_x_2_1  lead_x_up_2_1_8  1
    lead_x_2_1  lead_x_lo_2_1_8  -1
    lead_x_2_1  lead_x_up_2_1_9  1
    lead_x_2_1  lead_x_lo_2_1_9  -1
    lead_x_2_1  lead_x_up_2_1_10  1
    lead_x_2_1  lead_x_lo_2_1_10  -1
    lead_x_2_1  lead_x_up_2_1_11  1
    lead_x_2_1  lead_x_lo_2_1_11  -1
    lead_x_2_1  cone_dt_1_2_1_0_0  -0.18749999999999997
    lead_x_2_1  cone_dt_1_2_1_0_1  0.34645482469173255
    lead_x_2_1  cone_dt_1_2_1_0_2  0.3717918230151789
    lead_x_2_1  cone_dt_1_2_1_0_3  0.371791823015179
    lead_x_2_1  cone_dt_1_2_1_0_4  0.3464548246917325
    lead_x_2_1  cone_dt_1_2_1_0_5  -0.18749999999999997
    lead_x_2_1  cone_dt_1_2_1_1_1  0.3717918230151789
    lead_x_2_1  cone_dt_1_2_1_1_2  0.34645482469173255
    lead_x_2_1  cone_dt_1_2_1_1_3  0.2975075026092132
    lead_x_2_1  cone_dt_1_2_1_1_4  0.22828553587827027
    lead_x_2_1  cone_dt_1_2_1_1_5  -0.3247595264191645
    lead_x_2_1  cone_dt_1_2_1_2_0  0.18749999999999997
    lead_x_2_1  cone_dt_1_2_1_2_1  0.2975075026092132
    lead_x_2_1  cone_dt_1_2_1_2_2  0.22828553587827027
    lead_x_2_1  cone_dt_1_2_1_2_3  0.1435062871369087
    lead_x_2_1  cone_dt_1_2_1_2_4  0.04894732208251945
    lead_x_2_1  cone_dt_1_2_1_2_5  -0.375
    lead_x_2_1  cone_dt_1_2_1_3_0  0.3247595264191645
    lead_x_2_1  cone_dt_1_2_1_3_1  0.14350628713690866
    lead_x_2_1  cone_dt_1_2_1_3_2  0.04894732208251927
    lead_x_2_1  cone_dt_1_2_1_3_3  -0.048947322082519215
    lead_x_2_1  cone_dt_1_2_1_3_4  -0.14350628713690894
    lead_x_2_1  cone_dt_1_2_1_3_5  -0.3247595264191644
    lead_x_2_1  cone_dt_1_2_1_4_0  0.375
    lead_x_2_1  cone_dt_1_2_1_4_1  -0.04894732208251926
    lead_x_2_1  cone_dt_1_2_1_4_2  -0.1435062871369087
    lead_x_2_1  cone_dt_1_2_1_4_3  -0.22828553587827016
    lead_x_2_1  cone_dt_1_2_1_4_4  -0.29750750260921316
    lead_x_2_1  cone_dt_1_2_1_4_5  -0.1875000000000001
    lead_x_2_1  cone_dt_1_2_1_5_0  0.3247595264191644
    lead_x_2_1  cone_dt_1_2_1_5_1  -0.22828553587827033
    lead_x_2_1  cone_dt_1_2_1_5_2  -0.29750750260921316
    lead_x_2_1  cone_dt_1_2_1_5_3  -0.34645482469173255
    lead_x_2_1  cone_dt_1_2_1_5_4  -0.371791823015179
    lead_x_2_1  cone_dt_1_2_1_6_0  0.18749999999999997
    lead_x_2_1  cone_dt_1_2_1_6_1  -0.34645482469173255
    lead_x_2_1  cone_dt_1_2_1_6_2  -0.371791823015179
    lead_x_2_1  cone_dt_1_2_1_6_3  -0.3717918230151789
    lead_x_2_1  cone_dt_1_2_1_6_4  -0.3464548246917325
    lead_x_2_1  cone_dt_1_2_1_6_5  0.18750000000000006
    lead_x_2_1  cone_dt_1_2_1_7_1  -0.3717918230151789
    lead_x_2_1  cone_dt_1_2_1_7_2  -0.3464548246917325
    lead_x_2_1  cone_dt_1_2_1_7_3  -0.2975075026092133
    lead_x_2_1  cone_dt_1_2_1_7_4  -0.22828553587827033
    lead_x_2_1  cone_dt_1_2_1_7_5  0.3247595264191644
    lead_x_2_1  cone_dt_1_2_1_8_0  -0.18749999999999992
    lead_x_2_1  cone_dt_1_2_1_8_1  -0.2975075026092133
    lead_x_2_1  cone_dt_1_2_1_8_2  -0.22828553587827033
    lead_x_2_1  cone_dt_1_2_1_8_3  -0.14350628713690872
    lead_x_2_1  cone_dt_1_2_1_8_4  -0.04894732208251932
    lead_x_2_1  cone_dt_1_2_1_8_5  0.375
    lead_x_2_1  cone_dt_1_2_1_9_0  -0.3247595264191644
    lead_x_2_1  cone_dt_1_2_1_9_1  -0.14350628713690874
    lead_x_2_1  cone_dt_1_2_1_9_2  -0.04894732208251959
    lead_x_2_1  cone_dt_1_2_1_9_3  0.0489473220825193
    lead_x_2_1  cone_dt_1_2_1_9_4  0.14350628713690833
    lead_x_2_1  cone_dt_1_2_1_9_5  0.3247595264191646
    lead_x_2_1  cone_dt_1_2_1_10_0  -0.375
    lead_x_2_1  cone_dt_1_2_1_10_1  0.0489473220825193
    lead_x_2_1  cone_dt_1_2_1_10_2  0.14350628713690852
    lead_x_2_1  cone_dt_1_2_1_10_3  0.22828553587827022
    lead_x_2_1  cone_dt_1_2_1_10_4  0.29750750260921305
    lead_x_2_1  cone_dt_1_2_1_10_5  0.18750000000000017
    lead_x_2_1  cone_dt_1_2_1_11_0  -0.3247595264191646
    lead_x_2_1  cone_dt_1_2_1_11_1  0.22828553587826994
    lead_x_2_1  cone_dt_1_2_1_11_2  0.297507502609213
    lead_x_2_1  cone_dt_1_2_1_11_3  0.3464548246917325
    lead_x_2_1  cone_dt_1_2_1_11_4  0.3717918230151789
    lead_x_2_1  los_dt_0_2_0_1_6_1  0.375
    lead_x_2_1  los_dt_0_2_0_1_7_1  0.32475952641916456
    lead_x_2_1  los_dt_0_2_0_1_8_1  0.18750000000000017
    lead_x_2_1  los_dt_1_2_0_1_0_1  -0.375
    lead_x_2_1  los_dt_1_2_0_1_1_1  -0.3247595264191645
    lead_x_2_1  los_dt_1_2_0_1_2_1  -0.18750000000000006
    lead_x_2_1  los_dt_1_2_0_1_4_1  0.18749999999999992
    lead_x_2_1  los_dt_1_2_0_1_5_1  0.3247595264191645
    lead_x_2_1  los_dt_1_2_0_1_6_1  0.375
    lead_x_2_1  los_dt_1_2_0_1_7_1  0.32475952641916456
    lead_x_2_1  los_dt_1_2_0_1_8_1  0.18750000000000017
    lead_x_2_1  los_dt_1_2_0_1_10_1  -0.18750000000000006
    lead_x_2_1  los_dt_1_2_0_1_11_1  -0.3247595264191644
    lead_x_2_1  los_dt_0_2_1_1_0_1  -0.375
    lead_x_2_1  los_dt_0_2_1_1_1_1  -0.3247595264191645
    lead_x_2_1  los_dt_0_2_1_1_2_1  -0.18750000000000006
    lead_x_2_1  los_dt_0_2_1_1_4_1  0.18749999999999992
    lead_x_2_1  los_dt_0_2_1_1_11_1  -0.3247595264191644
    lead_x_2_1  los_dt_1_2_1_1_0_1  -0.375
    lead_x_2_1  los_dt_1_2_1_1_1_1  -0.3247595264191645
    lead_x_2_1  los_dt_1_2_1_1_2_1  -0.18750000000000006
    lead_x_2_1  los_dt_1_2_1_1_4_1  0.18749999999999992
    lead_x_2_1  los_dt_1_2_1_1_5_1  0.3247595264191645
    lead_x_2_1  los_dt_1_2_1_1_6_1  0.375
    lead_x_2_1  los_dt_1_2_1_1_7_1  0.32475952641916456
    lead_x_2_1  los_dt_1_2_1_1_8_1  0.18750000000000017
    lead_x_2_1  los_dt_1_2_1_1_10_1  -0.18750000000000006
    lead_x_2_1  los_dt_1_2_1_1_11_1  -0.3247595264191644
    lead_x_2_1  los_dt_0_2_2_1_0_1  -0.375
    lead_x_2_1  los_dt_0_2_2_1_1_1  -0.3247595264191645
    lead_x_2_1  los_dt_0_2_2_1_2_1  -0.18750000000000006
    lead_x_2_1  los_dt_0_2_2_1_10_1  -0.18750000000000006
    lead_x_2_1  los_dt_0_2_2_1_11_1  -0.3247595264191644
    lead_x_2_1  los_dt_0_2_2_1_13_1  -0.3668811386696029
    lead_x_2_1  los_dt_1_2_2_1_0_1  -0.375
    lead_x_2_1  los_dt_1_2_2_1_1_1  -0.3247595264191645
    lead_x_2_1  los_dt_1_2_2_1_2_1  -0.18750000000000006
    lead_x_2_1  los_dt_1_2_2_1_5_1  0.3247595264191645
    lead_x_2_1  los_dt_1_2_2_1_6_1  0.375
    lead_x_2_1  los_dt_1_2_2_1_7_1  0.32475952641916456
    lead_x_2_1  los_dt_1_2_2_1_8_1  0.18750000000000017
    lead_x_2_1  los_dt_1_2_2_1_10_1  -0.18750000000000006
    lead_x_2_1  los_dt_1_2_2_1_11_1  -0.3247595264191644
    lead_x_2_1  los_dt_1_2_2_1_12_1  0.058112913316954534
    lead_x_2_1  los_dt_1_2_2_1_13_1  -0.3668811386696029
    lead_x_2_1  los_dt_1_2_2_1_14_1  -0.09436269441185675
    lead_x_2_1  los_dt_1_2_2_1_15_1  0.3669561693700309
    lead_x_2_1  sweep_0_2_1_xp_1  1
    lead_x_2_1  sweep_0_2_1_xn_1  -1
    lead_x_2_1  sweep_1_2_1_xp_1  1
    lead_x_2_1  sweep_1_2_1_xn_1  -1
    lead_y_2_1  lead_y_up_2_1_0  1
    lead_y_2_1  lead_y_lo_2_1_0  -1
    lead_y_2_1  lead_y_up_2_1_1  1
    lead_y_2_1  lead_y_lo_2_1_1  -1
    lead_y_2_1  lead_y_up_2_1_2  1
    lead_y_2_1  lead_y_lo_2_1_2  -1
    lead_y_2_1  lead_y_up_2_1_3  1
    lead_y_2_1  lead_y_lo_2_1_3  -1
    lead_y_2_1  lead_y_up_2_1_4  1
    lead_y_2_1  lead_y_lo_2_1_4  -1
    lead_y_2_1  lead_y_up_2_1_5  1
    lead_y_2_1  lead_y_lo_2_1_5  -1
    lead_y_2_1  lead_y_up_2_1_6  1
    lead_y_2_1  lead_y_lo_2_1_6  -1
    lead_y_2_1  lead_y_up_2_1_7  1
    lead_y_2_1  lead_y_lo_2_1_7  -1
    lead_y_2_1  lead_y_up_2_1_8  1
    lead_y_2_1  lead_y_lo_2_1_8  -1
    lead_y_2_1  lead_y_up_2_1_9  1
    lead_y_2_1  lead_y_lo_2_1_9  -1
    lead_y_2_1  lead_y_up_2_1_10  1
    lead_y_2_1  lead_y_lo_2_1_10  -1
    lead_y_2_1  lead_y_up_2_1_11  1
    lead_y_2_1  lead_y_lo_2_1_11  -1
    lead_y_2_1  cone_dt_1_2_1_0_0  -0.3247595264191645
    lead_y_2_1  cone_dt_1_2_1_0_1  -0.14350628713690866
    lead_y_2_1  cone_dt_1_2_1_0_2  -0.04894732208251924
    lead_y_2_1  cone_dt_1_2_1_0_3  0.04894732208251924
    lead_y_2_1  cone_dt_1_2_1_0_4  0.1435062871369087
    lead_y_2_1  cone_dt_1_2_1_0_5  0.3247595264191645
    lead_y_2_1  cone_dt_1_2_1_1_0  -0.375
    lead_y_2_1  cone_dt_1_2_1_1_1  0.04894732208251924
    lead_y_2_1  cone_dt_1_2_1_1_2  0.14350628713690866
    lead_y_2_1  cone_dt_1_2_1_1_3  0.22828553587827027
    lead_y_2_1  cone_dt_1_2_1_1_4  0.2975075026092132
    lead_y_2_1  cone_dt_1_2_1_1_5  0.18750000000000006
    lead_y_2_1  cone_dt_1_2_1_2_0  -0.3247595264191645
    lead_y_2_1  cone_dt_1_2_1_2_1  0.22828553587827027
    lead_y_2_1  cone_dt_1_2_1_2_2  0.2975075026092132
    lead_y_2_1  cone_dt_1_2_1_2_3  0.3464548246917325
    lead_y_2_1  cone_dt_1_2_1_2_4  0.3717918230151789
    lead_y_2_1  cone_dt_1_2_1_3_0  -0.18749999999999997
    lead_y_2_1  cone_dt_1_2_1_3_1  0.34645482469173255
    lead_y_2_1  cone_dt_1_2_1_3_2  0.3717918230151789
    lead_y_2_1  cone_dt_1_2_1_3_3  0.3717918230151789
    lead_y_2_1  cone_dt_1_2_1_3_4  0.3464548246917324
    lead_y_2_1  cone_dt_1_2_1_3_5  -0.18750000000000008
    lead_y_2_1  cone_dt_1_2_1_4_1  0.3717918230151789
    lead_y_2_1  cone_dt_1_2_1_4_2  0.3464548246917325
    lead_y_2_1  cone_dt_1_2_1_4_3  0.2975075026092132
    lead_y_2_1  cone_dt_1_2_1_4_4  0.22828553587827025
    lead_y_2_1  cone_dt_1_2_1_4_5  -0.3247595264191644
    lead_y_2_1  cone_dt_1_2_1_5_0  0.18750000000000008
    lead_y_2_1  cone_dt_1_2_1_5_1  0.2975075026092131
    lead_y_2_1  cone_dt_1_2_1_5_2  0.22828553587827025
    lead_y_2_1  cone_dt_1_2_1_5_3  0.14350628713690855
    lead_y_2_1  cone_dt_1_2_1_5_4  0.04894732208251932
    lead_y_2_1  cone_dt_1_2_1_5_5  -0.375
    lead_y_2_1  cone_dt_1_2_1_6_0  0.3247595264191645
    lead_y_2_1  cone_dt_1_2_1_6_1  0.14350628713690855
    lead_y_2_1  cone_dt_1_2_1_6_2  0.04894732208251932
    lead_y_2_1  cone_dt_1_2_1_6_3  -0.048947322082519215
    lead_y_2_1  cone_dt_1_2_1_6_4  -0.14350628713690883
    lead_y_2_1  cone_dt_1_2_1_6_5  -0.3247595264191645
    lead_y_2_1  cone_dt_1_2_1_7_0  0.375
    lead_y_2_1  cone_dt_1_2_1_7_1  -0.048947322082519215
    lead_y_2_1  cone_dt_1_2_1_7_2  -0.14350628713690874
    lead_y_2_1  cone_dt_1_2_1_7_3  -0.22828553587827008
    lead_y_2_1  cone_dt_1_2_1_7_4  -0.2975075026092131
    lead_y_2_1  cone_dt_1_2_1_7_5  -0.18750000000000017
    lead_y_2_1  cone_dt_1_2_1_8_0  0.3247595264191645
    lead_y_2_1  cone_dt_1_2_1_8_1  -0.22828553587827008
    lead_y_2_1  cone_dt_1_2_1_8_2  -0.2975075026092131
    lead_y_2_1  cone_dt_1_2_1_8_3  -0.3464548246917325
    lead_y_2_1  cone_dt_1_2_1_8_4  -0.371791823015179
    lead_y_2_1  cone_dt_1_2_1_9_0  0.18750000000000017
    lead_y_2_1  cone_dt_1_2_1_9_1  -0.3464548246917325
    lead_y_2_1  cone_dt_1_2_1_9_2  -0.3717918230151789
    lead_y_2_1  cone_dt_1_2_1_9_3  -0.3717918230151789
    lead_y_2_1  cone_dt_1_2_1_9_4  -0.34645482469173267
    lead_y_2_1  cone_dt_1_2_1_9_5  0.18749999999999978
    lead_y_2_1  cone_dt_1_2_1_10_1  -0.3717918230151789
    lead_y_2_1  cone_dt_1_2_1_10_2  -0.34645482469173255
    lead_y_2_1  cone_dt_1_2_1_10_3  -0.2975075026092132
    lead_y_2_1  cone_dt_1_2_1_10_4  -0.2282855358782704
    lead_y_2_1  cone_dt_1_2_1_10_5  0.3247595264191644
    lead_y_2_1  cone_dt_1_2_1_11_0  -0.18749999999999978
    lead_y_2_1  cone_dt_1_2_1_11_1  -0.2975075026092134
    lead_y_2_1  cone_dt_1_2_1_11_2  -0.22828553587827044
    lead_y_2_1  cone_dt_1_2_1_11_3  -0.14350628713690883
    lead_y_2_1  cone_dt_1_2_1_11_4  -0.048947322082519756
    lead_y_2_1  cone_dt_1_2_1_11_5  0.375
    lead_y_2_1  los_dt_0_2_0_1_7_1  0.1874999999999999
    lead_y_2_1  los_dt_0_2_0_1_8_1  0.3247595264191644
    lead_y_2_1  los_dt_1_2_0_1_1_1  -0.18749999999999997
    lead_y_2_1  los_dt_1_2_0_1_2_1  -0.3247595264191645
    lead_y_2_1  los_dt_1_2_0_1_4_1  -0.3247595264191645
    lead_y_2_1  los_dt_1_2_0_1_5_1  -0.18749999999999997
    lead_y_2_1  los_dt_1_2_0_1_7_1  0.1874999999999999
    lead_y_2_1  los_dt_1_2_0_1_8_1  0.3247595264191644
    lead_y_2_1  los_dt_1_2_0_1_9_1  0.375
    lead_y_2_1  los_dt_1_2_0_1_10_1  0.3247595264191645
    lead_y_2_1  los_dt_1_2_0_1_11_1  0.18750000000000017
    lead_y_2_1  los_dt_0_2_1_1_1_1  -0.18749999999999997
    lead_y_2_1  los_dt_0_2_1_1_2_1  -0.3247595264191645
    lead_y_2_1  los_dt_0_2_1_1_3_1  -0.375
    lead_y_2_1  los_dt_0_2_1_1_4_1  -0.3247595264191645
    lead_y_2_1  los_dt_0_2_1_1_11_1  0.18750000000000017
    lead_y_2_1  los_dt_1_2_1_1_1_1  -0.18749999999999997
    lead_y_2_1  los_dt_1_2_1_1_2_1  -0.3247595264191645
    lead_y_2_1  los_dt_1_2_1_1_3_1  -0.375
    lead_y_2_1  los_dt_1_2_1_1_4_1  -0.3247595264191645
    lead_y_2_1  los_dt_1_2_1_1_5_1  -0.18749999999999997
    lead_y_2_1  los_dt_1_2_1_1_7_1  0.1874999999999999
    lead_y_2_1  los_dt_1_2_1_1_8_1  0.3247595264191644
    lead_y_2_1  los_dt_1_2_1_1_9_1  0.375
    lead_y_2_1  los_dt_1_2_1_1_10_1  0.3247595264191645
    lead_y_2_1  los_dt_1_2_1_1_11_1  0.18750000000000017
    lead_y_2_1  los_dt_0_2_2_1_1_1  -0.18749999999999997
    lead_y_2_1  los_dt_0_2_2_1_2_1  -0.3247595264191645
    lead_y_2_1  los_dt_0_2_2_1_9_1  0.375
    lead_y_2_1  los_dt_0_2_2_1_10_1  0.3247595264191645
    lead_y_2_1  los_dt_0_2_2_1_11_1  0.18750000000000017
    lead_y_2_1  los_dt_0_2_2_1_13_1  0.07760947164164675
    lead_y_2_1  los_dt_1_2_2_1_1_1  -0.18749999999999997
    lead_y_2_1  los_dt_1_2_2_1_2_1  -0.3247595264191645
    lead_y_2_1  los_dt_1_2_2_1_5_1  -0.18749999999999997
    lead_y_2_1  los_dt_1_2_2_1_7_1  0.1874999999999999
    lead_y_2_1  los_dt_1_2_2_1_8_1  0.3247595264191644
    lead_y_2_1  los_dt_1_2_2_1_9_1  0.375
    lead_y_2_1  los_dt_1_2_2_1_10_1  0.3247595264191645
    lead_y_2_1  los_dt_1_2_2_1_11_1  0.18750000000000017
    lead_y_2_1  los_dt_1_2_2_1_12_1  0.37046982239558485
    lead_y_2_1  los_dt_1_2_2_1_13_1  0.07760947164164675
    lead_y_2_1  los_dt_1_2_2_1_14_1  -0.36293344004560196
    lead_y_2_1  los_dt_1_2_2_1_15_1  -0.07725393039369068
    lead_y_2_1  sweep_0_2_1_yp_1  1
    lead_y_2_1  sweep_0_2_1_yn_1  -1
    lead_y_2_1  sweep_1_2_1_yp_1  1
    lead_y_2_1  sweep_1_2_1_yn_1  -1
    lead_x_2_2  lead_x_up_2_2_0  1
    lead_x_2_2  lead_x_lo_2_2_0  -1
    lead_x_2_2  lead_x_up_2_2_1  1
    lead_x_2_2  lead_x_lo_2_2_1  -1
    lead_x_2_2  lead_x_up_2_2_2  1
    lead_x_2_2  lead_x_lo_2_2_2  -1
    lead_x_2_2  lead_x_up_2_2_3  1
    lead_x_2_2  lead_x_lo_2_2_3  -1
    lead_x_2_2  lead_x_up_2_2_4  1
    lead_x_2_2  lead_x_lo_2_2_4  -1
    lead_x_2_2  lead_x_up_2_2_5  1
    lead_x_2_2  lead_x_lo_2_2_5  -1
    lead_x_2_2  lead_x_up_2_2_6  1
    lead_x_2_2  lead_x_lo_2_2_6  -1
    lead_x_2_2  lead_x_up_2_2_7  1
    lead_x_2_2  lead_x_lo_2_2_7  -1
    lead_x_2_2  lead_x_up_2_2_8  1
    lead_x_2_2  lead_x_lo_2_2_8  -1
    lead_x_2_2  lead_x_up_2_2_9  1
    lead_x_2_2  lead_x_lo_2_2_9  -1
    lead_x_2_2  lead_x_up_2_2_10  1
    lead_x_2_2  lead_x_lo_2_2_10  -1
    lead_x_2_2  lead_x_up_2_2_11  1
    lead_x_2_2  lead_x_lo_2_2_11  -1
    lead_x_2_2  cone_dt_1_2_2_0_0  -0.18749999999999997
    lead_x_2_2  cone_dt_1_2_2_0_1  0.34645482469173255
    lead_x_2_2  cone_dt_1_2_2_0_2  0.3717918230151789
    lead_x_2_2  cone_dt_1_2_2_0_3  0.371791823015179
    lead_x_2_2  cone_dt_1_2_2_0_4  0.3464548246917325
    lead_x_2_2  cone_dt_1_2_2_0_5  -0.18749999999999997
    lead_x_2_2  cone_dt_1_2_2_1_1  0.3717918230151789
    lead_x_2_2  cone_dt_1_2_2_1_2  0.34645482469173255
    lead_x_2_2  cone_dt_1_2_2_1_3  0.2975075026092132
    lead_x_2_2  cone_dt_1_2_2_1_4  0.22828553587827027
    lead_x_2_2  cone_dt_1_2_2_1_5  -0.3247595264191645
    lead_x_2_2  cone_dt_1_2_2_2_0  0.18749999999999997
    lead_x_2_2  cone_dt_1_2_2_2_1  0.2975075026092132
    lead_x_2_2  cone_dt_1_2_2_2_2  0.22828553587827027
    lead_x_2_2  cone_dt_1_2_2_2_3  0.1435062871369087
    lead_x_2_2  cone_dt_1_2_2_2_4  0.04894732208251945
    lead_x_2_2  cone_dt_1_2_2_2_5  -0.375
    lead_x_2_2  cone_dt_1_2_2_3_0  0.3247595264191645
    lead_x_2_2  cone_dt_1_2_2_3_1  0.14350628713690866
    lead_x_2_2  cone_dt_1_2_2_3_2  0.04894732208251927
    lead_x_2_2  cone_dt_1_2_2_3_3  -0.048947322082519215
    lead_x_2_2  cone_dt_1_2_2_3_4  -0.14350628713690894
    lead_x_2_2  cone_dt_1_2_2_3_5  -0.3247595264191644
    lead_x_2_2  cone_dt_1_2_2_4_0  0.375
    lead_x_2_2  cone_dt_1_2_2_4_1  -0.04894732208251926
    lead_x_2_2  cone_dt_1_2_2_4_2  -0.1435062871369087
    lead_x_2_2  cone_dt_1_2_2_4_3  -0.22828553587827016
    lead_x_2_2  cone_dt_1_2_2_4_4  -0.29750750260921316
    lead_x_2_2  cone_dt_1_2_2_4_5  -0.1875000000000001
    lead_x_2_2  cone_dt_1_2_2_5_0  0.3247595264191644
    lead_x_2_2  cone_dt_1_2_2_5_1  -0.22828553587827033
    lead_x_2_2  cone_dt_1_2_2_5_2  -0.29750750260921316
    lead_x_2_2  cone_dt_1_2_2_5_3  -0.34645482469173255
    lead_x_2_2  cone_dt_1_2_2_5_4  -0.371791823015179
    lead_x_2_2  cone_dt_1_2_2_6_0  0.18749999999999997
    lead_x_2_2  cone_dt_1_2_2_6_1  -0.34645482469173255
    lead_x_2_2  cone_dt_1_2_2_6_2  -0.371791823015179
    lead_x_2_2  cone_dt_1_2_2_6_3  -0.3717918230151789
    lead_x_2_2  cone_dt_1_2_2_6_4  -0.3464548246917325
    lead_x_2_2  cone_dt_1_2_2_6_5  0.18750000000000006
    lead_x_2_2  cone_dt_1_2_2_7_1  -0.3717918230151789
    lead_x_2_2  cone_dt_1_2_2_7_2  -0.3464548246917325
    lead_x_2_2  cone_dt_1_2_2_7_3  -0.2975075026092133
    lead_x_2_2  cone_dt_1_2_2_7_4  -0.22828553587827033
    lead_x_2_2  cone_dt_1_2_2_7_5  0.3247595264191644
    lead_x_2_2  cone_dt_1_2_2_8_0  -0.18749999999999992
    lead_x_2_2  cone_dt_1_2_2_8_1  -0.2975075026092133
    lead_x_2_2  cone_dt_1_2_2_8_2  -0.22828553587827033
    lead_x_2_2  cone_dt_1_2_2_8_3  -0.14350628713690872
    lead_x_2_2  cone_dt_1_2_2_8_4  -0.04894732208251932
    lead_x_2_2  cone_dt_1_2_2_8_5  0.375
    lead_x_2_2  cone_dt_1_2_2_9_0  -0.3247595264191644
    lead_x_2_2  cone_dt_1_2_2_9_1  -0.14350628713690874
    lead_x_2_2  cone_dt_1_2_2_9_2  -0.04894732208251959
    lead_x_2_2  cone_dt_1_2_2_9_3  0.0489473220825193
    lead_x_2_2  cone_dt_1_2_2_9_4  0.14350628713690833
    lead_x_2_2  cone_dt_1_2_2_9_5  0.3247595264191646
    lead_x_2_2  cone_dt_1_2_2_10_0  -0.375
    lead_x_2_2  cone_dt_1_2_2_10_1  0.0489473220825193
    lead_x_2_2  cone_dt_1_2_2_10_2  0.14350628713690852
    lead_x_2_2  cone_dt_1_2_2_10_3  0.22828553587827022
    lead_x_2_2  cone_dt_1_2_2_10_4  0.29750750260921305
    lead_x_2_2  cone_dt_1_2_2_10_5  0.18750000000000017
    lead_x_2_2  cone_dt_1_2_2_11_0  -0.3247595264191646
    lead_x_2_2  cone_dt_1_2_2_11_1  0.22828553587826994
    lead_x_2_2  cone_dt_1_2_2_11_2  0.297507502609213
    lead_x_2_2  cone_dt_1_2_2_11_3  0.3464548246917325
    lead_x_2_2  cone_dt_1_2_2_11_4  0.3717918230151789
    lead_x_2_2  los_dt_0_2_0_2_6_1  0.375
    lead_x_2_2  los_dt_0_2_0_2_7_1  0.32475952641916456
    lead_x_2_2  los_dt_0_2_0_2_8_1  0.18750000000000017
    lead_x_2_2  los_dt_1_2_0_2_0_1  -0.375
    lead_x_2_2  los_dt_1_2_0_2_1_1  -0.3247595264191645
    lead_x_2_2  los_dt_1_2_0_2_2_1  -0.18750000000000006
    lead_x_2_2  los_dt_1_2_0_2_4_1  0.18749999999999992
    lead_x_2_2  los_dt_1_2_0_2_5_1  0.3247595264191645
    lead_x_2_2  los_dt_1_2_0_2_6_1  0.375
    lead_x_2_2  los_dt_1_2_0_2_7_1  0.32475952641916456
    lead_x_2_2  los_dt_1_2_0_2_8_1  0.18750000000000017
    lead_x_2_2  los_dt_1_2_0_2_10_1  -0.18750000000000006
    lead_x_2_2  los_dt_1_2_0_2_11_1  -0.3247595264191644
    lead_x_2_2  los_dt_0_2_1_2_0_1  -0.375
    lead_x_2_2  los_dt_0_2_1_2_1_1  -0.3247595264191645
    lead_x_2_2  los_dt_0_2_1_2_2_1  -0.18750000000000006
    lead_x_2_2  los_dt_0_2_1_2_4_1  0.18749999999999992
    lead_x_2_2  los_dt_0_2_1_2_11_1  -0.3247595264191644
    lead_x_2_2  los_dt_1_2_1_2_0_1  -0.375
    lead_x_2_2  los_dt_1_2_1_2_1_1  -0.3247595264191645
    lead_x_2_2  los_dt_1_2_1_2_2_1  -0.18750000000000006
    lead_x_2_2  los_dt_1_2_1_2_4_1  0.18749999999999992
    lead_x_2_2  los_dt_1_2_1_2_5_1  0.3247595264191645
    lead_x_2_2  los_dt_1_2_1_2_6_1  0.375
    lead_x_2_2  los_dt_1_2_1_2_7_1  0.32475952641916456
    lead_x_2_2  los_dt_1_2_1_2_8_1  0.18750000000000017
    lead_x_2_2  los_dt_1_2_1_2_10_1  -0.18750000000000006
    lead_x_2_2  los_dt_1_2_1_2_11_1  -0.3247595264191644
    lead_x_2_2  los_dt_0_2_2_2_0_1  -0.375
    lead_x_2_2  los_dt_0_2_2_2_1_1  -0.3247595264191645
    lead_x_2_2  los_dt_0_2_2_2_2_1  -0.18750000000000006
    lead_x_2_2  los_dt_0_2_2_2_10_1  -0.18750000000000006
    lead_x_2_2  los_dt_0_2_2_2_11_1  -0.3247595264191644
    lead_x_2_2  los_dt_0_2_2_2_13_1  -0.3668811386696029
    lead_x_2_2  los_dt_1_2_2_2_0_1  -0.375
    lead_x_2_2  los_dt_1_2_2_2_1_1  -0.3247595264191645
    lead_x_2_2  los_dt_1_2_2_2_2_1  -0.18750000000000006
    lead_x_2_2  los_dt_1_2_2_2_5_1  0.3247595264191645
    lead_x_2_2  los_dt_1_2_2_2_6_1  0.375
    lead_x_2_2  los_dt_1_2_2_2_7_1  0.32475952641916456
    lead_x_2_2  los_dt_1_2_2_2_8_1  0.18750000000000017
    lead_x_2_2  los_dt_1_2_2_2_10_1  -0.18750000000000006
    lead_x_2_2  los_dt_1_2_2_2_11_1  -0.3247595264191644
    lead_x_2_2  los_dt_1_2_2_2_12_1  0.058112913316954534
    lead_x_2_2  los_dt_1_2_2_2_13_1  -0.3668811386696029
    lead_x_2_2  los_dt_1_2_2_2_14_1  -0.09436269441185675
    lead_x_2_2  los_dt_1_2_2_2_15_1  0.3669561693700309
    lead_x_2_2  sweep_0_2_2_xp_1  1
    lead_x_2_2  sweep_0_2_2_xn_1  -1
    lead_x_2_2  sweep_1_2_2_xp_1  1
    lead_x_2_2  sweep_1_2_2_xn_1  -1
    lead_y_2_2  lead_y_up_2_2_0  1
    lead_y_2_2  lead_y_lo_2_2_0  -1
    lead_y_2_2  lead_y_up_2_2_1  1
    lead_y_2_2  lead_y_lo_2_2_1  -1
    lead_y_2_2  lead_y_up_2_2_2  1
    lead_y_2_2  lead_y_lo_2_2_2  -1
    lead_y_2_2  lead_y_up_2_2_3  1
    lead_y_2_2  lead_y_lo_2_2_3  -1
    lead_y_2_2  lead_y_up_2_2_4  1
    lead_y_2_2  lead_y_lo_2_2_4  -1
    lead_y_2_2  lead_y_up_2_2_5  1
    lead_y_2_2  lead_y_lo_2_2_5  -1
    lead_y_2_2  lead_y_up_2_2_6  1
    lead_y_2_2  lead_y_lo_2_2_6  -1
    lead_y_2_2  lead_y_up_2_2_7  1
    lead_y_2_2  lead_y_lo_2_2_7  -1
    lead_y_2_2  lead_y_up_2_2_8  1
    lead_y_2_2  lead_y_lo_2_2_8  -1
    lead_y_2_2  lead_y_up_2_2_9  1
    lead_y_2_2  lead_y_lo_2_2_9  -1
    lead_y_2_2  lead_y_up_2_2_10  1
    lead_y_2_2  lead_y_lo_2_2_10  -1
    lead_y_2_2  lead_y_up_2_2_11  1
    lead_y_2_2  lead_y_lo_2_2_11  -1
    lead_y_2_2  cone_dt_1_2_2_0_0  -0.3247595264191645
    lead_y_2_2  cone_dt_1_2_2_0_1  -0.14350628713690866
    lead_y_2_2  cone_dt_1_2_2_0_2  -0.04894732208251924
    lead_y_2_2  cone_dt_1_2_2_0_3  0.04894732208251924
    lead_y_2_2  cone_dt_1_2_2_0_4  0.1435062871369087
    lead_y_2_2  cone_dt_1_2_2_0_5  0.3247595264191645
    lead_y_2_2  cone_dt_1_2_2_1_0  -0.375
    lead_y_2_2  cone_dt_1_2_2_1_1  0.04894732208251924
    lead_y_2_2  cone_dt_1_2_2_1_2  0.14350628713690866
    lead_y_2_2  cone_dt_1_2_2_1_3  0.22828553587827027
    lead_y_2_2  cone_dt_1_2_2_1_4  0.2975075026092132
    lead_y_2_2  cone_dt_1_2_2_1_5  0.18750000000000006
    lead_y_2_2  cone_dt_1_2_2_2_0  -0.3247595264191645
    lead_y_2_2  cone_dt_1_2_2_2_1  0.22828553587827027
    lead_y_2_2  cone_dt_1_2_2_2_2  0.2975075026092132
    lead_y_2_2  cone_dt_1_2_2_2_3  0.3464548246917325
    lead_y_2_2  cone_dt_1_2_2_2_4  0.3717918230151789
    lead_y_2_2  cone_dt_1_2_2_3_0  -0.18749999999999997
    lead_y_2_2  cone_dt_1_2_2_3_1  0.34645482469173255
    lead_y_2_2  cone_dt_1_2_2_3_2  0.3717918230151789
    lead_y_2_2  cone_dt_1_2_2_3_3  0.3717918230151789
    lead_y_2_2  cone_dt_1_2_2_3_4  0.3464548246917324
    lead_y_2_2  cone_dt_1_2_2_3_5  -0.18750000000000008
    lead_y_2_2  cone_dt_1_2_2_4_1  0.3717918230151789
    lead_y_2_2  cone_dt_1_2_2_4_2  0.3464548246917325
    lead_y_2_2  cone_dt_1_2_2_4_3  0.2975075026092132
    lead_y_2_2  cone_dt_1_2_2_4_4  0.22828553587827025
    lead_y_2_2  cone_dt_1_2_2_4_5  -0.3247595264191644
    lead_y_2_2  cone_dt_1_2_2_5_0  0.18750000000000008
    lead_y_2_2  cone_dt_1_2_2_5_1  0.2975075026092131
    lead_y_2_2  cone_dt_1_2_2_5_2  0.22828553587827025
    lead_y_2_2  cone_dt_1_2_2_5_3  0.14350628713690855
    lead_y_2_2  cone_dt_1_2_2_5_4  0.04894732208251932
    lead_y_2_2  cone_dt_1_2_2_5_5  -0.375
    lead_y_2_2  cone_dt_1_2_2_6_0  0.3247595264191645
    lead_y_2_2  cone_dt_1_2_2_6_1  0.14350628713690855
    lead_y_2_2  cone_dt_1_2_2_6_2  0.04894732208251932
    lead_y_2_2  cone_dt_1_2_2_6_3  -0.048947322082519215
    lead_y_2_2  cone_dt_1_2_2_6_4  -0.14350628713690883
    lead_y_2_2  cone_dt_1_2_2_6_5  -0.3247595264191645
    lead_y_2_2  cone_dt_1_2_2_7_0  0.375
    lead_y_2_2  cone_dt_1_2_2_7_1  -0.048947322082519215
    lead_y_2_2  cone_dt_1_2_2_7_2  -0.14350628713690874
    lead_y_2_2  cone_dt_1_2_2_7_3  -0.22828553587827008
    lead_y_2_2  cone_dt_1_2_2_7_4  -0.2975075026092131
    lead_y_2_2  cone_dt_1_2_2_7_5  -0.18750000000000017
    lead_y_2_2  cone_dt_1_2_2_8_0  0.3247595264191645
    lead_y_2_2  cone_dt_1_2_2_8_1  -0.22828553587827008
    lead_y_2_2  cone_dt_1_2_2_8_2  -0.2975075026092131
    lead_y_2_2  cone_dt_1_2_2_8_3  -0.3464548246917325
    lead_y_2_2  cone_dt_1_2_2_8_4  -0.371791823015179
    lead_y_2_2  cone_dt_1_2_2_9_0  0.18750000000000017
    lead_y_2_2  cone_dt_1_2_2_9_1  -0.3464548246917325
    lead_y_2_2  cone_dt_1_2_2_9_2  -0.3717918230151789
    lead_y_2_2  cone_dt_1_2_2_9_3  -0.3717918230151789
    lead_y_2_2  cone_dt_1_2_2_9_4  -0.34645482469173267
    lead_y_2_2  cone_dt_1_2_2_9_5  0.18749999999999978
    lead_y_2_2  cone_dt_1_2_2_10_1  -0.3717918230151789
    lead_y_2_2  cone_dt_1_2_2_10_2  -0.34645482469173255
    lead_y_2_2  cone_dt_1_2_2_10_3  -0.2975075026092132
    lead_y_2_2  cone_dt_1_2_2_10_4  -0.2282855358782704
    lead_y_2_2  cone_dt_1_2_2_10_5  0.3247595264191644
    lead_y_2_2  cone_dt_1_2_2_11_0  -0.18749999999999978
    lead_y_2_2  cone_dt_1_2_2_11_1  -0.2975075026092134
    lead_y_2_2  cone_dt_1_2_2_11_2  -0.22828553587827044
    lead_y_2_2  cone_dt_1_2_2_11_3  -0.14350628713690883
    lead_y_2_2  cone_dt_1_2_2_11_4  -0.048947322082519756
    lead_y_2_2  cone_dt_1_2_2_11_5  0.375
    lead_y_2_2  los_dt_0_2_0_2_7_1  0.1874999999999999
    lead_y_2_2  los_dt_0_2_0_2_8_1  0.3247595264191644
    lead_y_2_2  los_dt_1_2_0_2_1_1  -0.18749999999999997
    lead_y_2_2  los_dt_1_2_0_2_2_1  -0.3247595264191645
    lead_y_2_2  los_dt_1_2_0_2_4_1  -0.3247595264191645
    lead_y_2_2  los_dt_1_2_0_2_5_1  -0.18749999999999997
    lead_y_2_2  los_dt_1_2_0_2_7_1  0.1874999999999999
    lead_y_2_2  los_dt_1_2_0_2_8_1  0.3247595264191644
    lead_y_2_2  los_dt_1_2_0_2_9_1  0.375
    lead_y_2_2  los_dt_1_2_0_2_10_1  0.3247595264191645
    lead_y_2_2  los_dt_1_2_0_2_11_1  0.18750000000000017
    lead_y_2_2  los_dt_0_2_1_2_1_1  -0.18749999999999997
    lead_y_2_2  los_dt_0_2_1_2_2_1  -0.3247595264191645
    lead_y_2_2  los_dt_0_2_1_2_3_1  -0.375
    lead_y_2_2  los_dt_0_2_1_2_4_1  -0.3247595264191645
    lead_y_2_2  los_dt_0_2_1_2_11_1  0.18750000000000017
    lead_y_2_2  los_dt_1_2_1_2_1_1  -0.18749999999999997
    lead_y_2_2  los_dt_1_2_1_2_2_1  -0.3247595264191645
    lead_y_2_2  los_dt_1_2_1_2_3_1  -0.375
    lead_y_2_2  los_dt_1_2_1_2_4_1  -0.3247595264191645
    lead_y_2_2  los_dt_1_2_1_2_5_1  -0.18749999999999997
    lead_y_2_2  los_dt_1_2_1_2_7_1  0.1874999999999999
    lead_y_2_2  los_dt_1_2_1_2_8_1  0.3247595264191644
    lead_y_2_2  los_dt_1_2_1_2_9_1  0.375
    lead_y_2_2  los_dt_1_2_1_2_10_1  0.3247595264191645
    lead_y_2_2  los_dt_1_2_1_2_11_1  0.18750000000000017
    lead_y_2_2  los_dt_0_2_2_2_1_1  -0.18749999999999997
    lead_y_2_2  los_dt_0_2_2_2_2_1  -0.3247595264191645
    lead_y_2_2  los_dt_0_2_2_2_9_1  0.375
    lead_y_2_2  los_dt_0_2_2_2_10_1  0.3247595264191645
    lead_y_2_2  los_dt_0_2_2_2_11_1  0.18750000000000017
    lead_y_2_2  los_dt_0_2_2_2_13_1  0.07760947164164675
    lead_y_2_2  los_dt_1_2_2_2_1_1  -0.18749999999999997
    lead_y_2_2  los_dt_1_2_2_2_2_1  -0.3247595264191645
    lead_y_2_2  los_dt_1_2_2_2_5_1  -0.18749999999999997
    lead_y_2_2  los_dt_1_2_2_2_7_1  0.1874999999999999
    lead_y_2_2  los_dt_1_2_2_2_8_1  0.3247595264191644
    lead_y_2_2  los_dt_1_2_2_2_9_1  0.375
    lead_y_2_2  los_dt_1_2_2_2_10_1  0.3247595264191645
    lead_y_2_2  los_dt_1_2_2_2_11_1  0.18750000000000017
    lead_y_2_2  los_dt_1_2_2_2_12_1  0.37046982239558485
    lead_y_2_2  los_dt_1_2_2_2_13_1  0.07760947164164675
    lead_y_2_2  los_dt_1_2_2_2_14_1  -0.36293344004560196
    lead_y_2_2  los_dt_1_2_2_2_15_1  -0.07725393039369068
    lead_y_2_2  sweep_0_2_2_yp_1  1
    lead_y_2_2  sweep_0_2_2_yn_1  -1
    lead_y_2_2  sweep_1_2_2_yp_1  1
    lead_y_2_2  sweep_1_2_2_yn_1  -1
    psi_0_0   psi_def_0_0  1
    psi_0_0   disc2_0_0  1
    psi_0_0   disc3_0_0  1
    psi_0_1   psi_def_0_1  1
    psi_0_1   disc2_0_0  -1
    psi_0_1   disc3_0_0  -1
    psi_0_1   disc1_0_1  -1
    psi_0_1   disc2_0_1  1
    psi_0_1   disc3_0_1  1
    psi_0_2   psi_def_0_2  1
    psi_0_2   disc1_0_1  1
    psi_0_2   disc2_0_1  -1
    psi_0_2   disc3_0_1  -1
    psi_0_2   disc1_0_2  -1
    psi_0_2   disc2_0_2  1
    psi_0_2   disc3_0_2  1
    psi_0_3   psi_def_0_3  1
    psi_0_3   disc1_0_2  1
    psi_0_3   disc2_0_2  -1
    psi_0_3   disc3_0_2  -1
    dpsibar_0_0  disc3_0_0  1
    dpsibar_0_0  dpsiabs_p_0_0  -1
    dpsibar_0_0  dpsiabs_n_0_0  1
    MARKER0006  'MARKER'  'INTORG'
    bdisc1_0_0  disc3_0_0  6.283185307179586
    bdisc1_0_0  disc_excl_0_0  1
    bdisc2_0_0  disc2_0_0  -1.0471975511965974
    bdisc2_0_0  disc3_0_0  -6.283185307179586
    bdisc2_0_0  disc_excl_0_0  1
    MARKER0007  'MARKER'  'INTEND'
    dpsibar_0_1  disc3_0_1  1
    dpsibar_0_1  dpsiabs_p_0_1  -1
    dpsibar_0_1  dpsiabs_n_0_1  1
    MARKER0008  'MARKER'  'INTORG'
    bdisc1_0_1  disc1_0_1  -2.617993877991494
    bdisc1_0_1  disc3_0_1  6.283185307179586
    bdisc1_0_1  disc_excl_0_1  1
    bdisc2_0_1  disc2_0_1  -2.617993877991494
    bdisc2_0_1  disc3_0_1  -6.283185307179586
    bdisc2_0_1  disc_excl_0_1  1
    MARKER0009  'MARKER'  'INTEND'
    dpsibar_0_2  disc3_0_2  1
    dpsibar_0_2  dpsiabs_p_0_2  -1
    dpsibar_0_2  dpsiabs_n_0_2  1
    MARKER0010  'MARKER'  'INTORG'
    bdisc1_0_2  disc1_0_2  -2.617993877991494
    bdisc1_0_2  disc3_0_2  6.283185307179586
    bdisc1_0_2  disc_excl_0_2  1
    bdisc2_0_2  disc2_0_2  -2.617993877991494
    bdisc2_0_2  disc3_0_2  -6.283185307179586
    bdisc2_0_2  disc_excl_0_2  1
    MARKER0011  'MARKER'  'INTEND'
    psi_1_0   psi_def_1_0  1
    psi_1_0   disc3_1_0  1
    psi_1_1   psi_def_1_1  1
    psi_1_1   disc3_1_0  -1
    psi_1_1   disc1_1_1  -1
    psi_1_1   disc2_1_1  1
    psi_1_1   disc3_1_1  1
    psi_1_2   psi_def_1_2  1
    psi_1_2   disc1_1_1  1
    psi_1_2   disc2_1_1  -1
    psi_1_2   disc3_1_1  -1
    psi_1_2   disc1_1_2  -1
    psi_1_2   disc2_1_2  1
    psi_1_2   disc3_1_2  1
    psi_1_3   psi_def_1_3  1
    psi_1_3   disc1_1_2  1
    psi_1_3   disc2_1_2  -1
    psi_1_3   disc3_1_2  -1
    dpsibar_1_0  disc3_1_0  1
    dpsibar_1_0  dpsiabs_p_1_0  -1
    dpsibar_1_0  dpsiabs_n_1_0  1
    MARKER0012  'MARKER'  'INTORG'
    bdisc1_1_0  disc3_1_0  6.283185307179586
    bdisc1_1_0  disc_excl_1_0  1
    bdisc2_1_0  disc3_1_0  -6.283185307179586
    bdisc2_1_0  disc_excl_1_0  1
    MARKER0013  'MARKER'  'INTEND'
    dpsibar_1_1  disc3_1_1  1
    dpsibar_1_1  dpsiabs_p_1_1  -1
    dpsibar_1_1  dpsiabs_n_1_1  1
    MARKER0014  'MARKER'  'INTORG'
    bdisc1_1_1  disc1_1_1  -2.617993877991494
    bdisc1_1_1  disc3_1_1  6.283185307179586
    bdisc1_1_1  disc_excl_1_1  1
    bdisc2_1_1  disc2_1_1  -2.617993877991494
    bdisc2_1_1  disc3_1_1  -6.283185307179586
    bdisc2_1_1  disc_excl_1_1  1
    MARKER0015  'MARKER'  'INTEND'
    dpsibar_1_2  disc3_1_2  1
    dpsibar_1_2  dpsiabs_p_1_2  -1
    dpsibar_1_2  dpsiabs_n_1_2  1
    MARKER0016  'MARKER'  'INTORG'
    bdisc1_1_2  disc1_1_2  -2.617993877991494
    bdisc1_1_2  disc3_1_2  6.283185307179586
    bdisc1_1_2  disc_excl_1_2  1
    bdisc2_1_2  disc2_1_2  -2.617993877991494
    bdisc2_1_2  disc3_1_2  -6.283185307179586
    bdisc2_1_2  disc_excl_1_2  1
    MARKER0017  'MARKER'  'INTEND'
    psi_2_0   psi_def_2_0  1
    psi_2_0   disc1_2_0  -1
    psi_2_0   disc3_2_0  1
    psi_2_1   psi_def_2_1  1
    psi_2_1   disc1_2_0  1
    psi_2_1   disc3_2_0  -1
    psi_2_1   disc1_2_1  -1
    psi_2_1   disc2_2_1  1
    psi_2_1   disc3_2_1  1
    psi_2_2   psi_def_2_2  1
    psi_2_2   disc1_2_1  1
    psi_2_2   disc2_2_1  -1
    psi_2_2   disc3_2_1  -1
    psi_2_2   disc1_2_2  -1
    psi_2_2   disc2_2_2  1
    psi_2_2   disc3_2_2  1
    psi_2_3   psi_def_2_3  1
    psi_2_3   disc1_2_2  1
    psi_2_3   disc2_2_2  -1
    psi_2_3   disc3_2_2  -1
    dpsibar_2_0  disc3_2_0  1
    dpsibar_2_0  dpsiabs_p_2_0  -1
    dpsibar_2_0  dpsiabs_n_2_0  1
    MARKER0018  'MARKER'  'INTORG'
    bdisc1_2_0  disc1_2_0  -1.5707963267948966
    bdisc1_2_0  disc3_2_0  6.283185307179586
    bdisc1_2_0  disc_excl_2_0  1
    bdisc2_2_0  disc3_2_0  -6.283185307179586
    bdisc2_2_0  disc_excl_2_0  1
    MARKER0019  'MARKER'  'INTEND'
    dpsibar_2_1  disc3_2_1  1
    dpsibar_2_1  dpsiabs_p_2_1  -1
    dpsibar_2_1  dpsiabs_n_2_1  1
    MARKER0020  'MARKER'  'INTORG'
    bdisc1_2_1  disc1_2_1  -2.617993877991494
    bdisc1_2_1  disc3_2_1  6.283185307179586
    bdisc1_2_1  disc_excl_2_1  1
    bdisc2_2_1  disc2_2_1  -2.617993877991494
    bdisc2_2_1  disc3_2_1  -6.283185307179586
    bdisc2_2_1  disc_excl_2_1  1
    MARKER0021  'MARKER'  'INTEND'
    dpsibar_2_2  disc3_2_2  1
    dpsibar_2_2  dpsiabs_p_2_2  -1
    dpsibar_2_2  dpsiabs_n_2_2  1
    MARKER0022  'MARKER'  'INTORG'
    bdisc1_2_2  disc1_2_2  -2.617993877991494
    bdisc1_2_2  disc3_2_2  6.283185307179586
    bdisc1_2_2  disc_excl_2_2  1
    bdisc2_2_2  disc2_2_2  -2.617993877991494
    bdisc2_2_2  disc3_2_2  -6.283185307179586
    bdisc2_2_2  disc_excl_2_2  1
    bcon_0_1_0  indeg_1_0  1
    bcon_0_1_0  outdeg_0_0  1
    bcon_0_1_0  los_pick_0_1_0_0_0  -1
    bcon_0_1_0  los_pick_0_1_1_0_0  -1
    bcon_0_1_0  los_pick_0_1_2_0_0  -1
    bcon_0_1_0  front_pick_0_1_0  -1
    bcon_0_1_1  indeg_1_1  1
    bcon_0_1_1  outdeg_0_1  1
    bcon_0_1_1  cone_0_1_1_0_0  3.5065257242972145
    bcon_0_1_1  cone_0_1_1_0_1  0.10917692427272607
    bcon_0_1_1  cone_0_1_1_0_5  2.172846602469179
    bcon_0_1_1  cone_0_1_1_1_0  2.571
    bcon_0_1_1  cone_0_1_1_1_5  2.791429534864881
    bcon_0_1_1  cone_0_1_1_2_0  3.2115257242972155
    bcon_0_1_1  cone_0_1_1_2_5  2.7209999999999996
    bcon_0_1_1  cone_0_1_1_3_0  3.0504745466320617
    bcon_0_1_1  cone_0_1_1_3_5  3.561429534864881
    bcon_0_1_1  cone_0_1_1_4_0  2.1310000000000007
    bcon_0_1_1  cone_0_1_1_4_5  3.506525724297215
    bcon_0_1_1  cone_0_1_1_5_0  2.280474546632062
    bcon_0_1_1  cone_0_1_1_5_3  0.06493336261214644
    bcon_0_1_1  cone_0_1_1_5_4  0.029414728339691276
    bcon_0_1_1  cone_0_1_1_5_5  2.571
    bcon_0_1_1  cone_0_1_1_6_0  1.87784660246918
    bcon_0_1_1  cone_0_1_1_6_1  0.06493336261214688
    bcon_0_1_1  cone_0_1_1_6_2  0.029414728339691276
    bcon_0_1_1  cone_0_1_1_6_3  0.23042506435857169
    bcon_0_1_1  cone_0_1_1_6_4  0.6542658484543877
    bcon_0_1_1  cone_0_1_1_6_5  3.2115257242972155
    bcon_0_1_1  cone_0_1_1_7_0  1.031
    bcon_0_1_1  cone_0_1_1_7_1  0.2304250643585739
    bcon_0_1_1  cone_0_1_1_7_2  0.6542658484543851
    bcon_0_1_1  cone_0_1_1_7_3  0.8593292118212124
    bcon_0_1_1  cone_0_1_1_7_4  0.8316404251288336
    bcon_0_1_1  cone_0_1_1_7_5  3.0504745466320635
    bcon_0_1_1  cone_0_1_1_8_0  2.1728466024691793
    bcon_0_1_1  cone_0_1_1_8_1  0.8593292118212119
    bcon_0_1_1  cone_0_1_1_8_2  0.8316404251288336
    bcon_0_1_1  cone_0_1_1_8_3  0.5730864334324579
    bcon_0_1_1  cone_0_1_1_8_4  0.10128726398550514
    bcon_0_1_1  cone_0_1_1_8_5  2.1310000000000002
    bcon_0_1_1  cone_0_1_1_9_0  2.7914295348648808
    bcon_0_1_1  cone_0_1_1_9_1  0.5730864334324579
    bcon_0_1_1  cone_0_1_1_9_2  0.1012872639855078
    bcon_0_1_1  cone_0_1_1_9_3  0.02427681057567943
    bcon_0_1_1  cone_0_1_1_9_4  0.3473032083370513
    bcon_0_1_1  cone_0_1_1_9_5  2.280474546632063
    bcon_0_1_1  cone_0_1_1_10_0  2.721
    bcon_0_1_1  cone_0_1_1_10_1  0.024276810575675878
    bcon_0_1_1  cone_0_1_1_10_2  0.3473032083370544
    bcon_0_1_1  cone_0_1_1_10_3  0.47247118201369087
    bcon_0_1_1  cone_0_1_1_10_4  0.39125074104938395
    bcon_0_1_1  cone_0_1_1_10_5  1.877846602469181
    bcon_0_1_1  cone_0_1_1_11_0  3.56142953486488
    bcon_0_1_1  cone_0_1_1_11_1  0.4724711820136904
    bcon_0_1_1  cone_0_1_1_11_2  0.39125074104938573
    bcon_0_1_1  cone_0_1_1_11_3  0.10917692427272785
    bcon_0_1_1  cone_0_1_1_11_5  1.031
    bcon_0_1_1  los_pick_0_1_0_1_0  -1
    bcon_0_1_1  los_pick_0_1_1_1_0  -1
    bcon_0_1_1  los_pick_0_1_2_1_0  -1
    bcon_0_1_1  front_pick_0_1_1  -1
    bcon_0_1_2  indeg_1_2  1
    bcon_0_1_2  outdeg_0_2  1
    bcon_0_1_2  cone_0_1_2_0_0  3.5065257242972145
    bcon_0_1_2  cone_0_1_2_0_1  0.10917692427272607
    bcon_0_1_2  cone_0_1_2_0_5  2.172846602469179
    bcon_0_1_2  cone_0_1_2_1_0  2.571
    bcon_0_1_2  cone_0_1_2_1_5  2.791429534864881
    bcon_0_1_2  cone_0_1_2_2_0  3.2115257242972155
    bcon_0_1_2  cone_0_1_2_2_5  2.7209999999999996
    bcon_0_1_2  cone_0_1_2_3_0  3.0504745466320617
    bcon_0_1_2  cone_0_1_2_3_5  3.561429534864881
    bcon_0_1_2  cone_0_1_2_4_0  2.1310000000000007
    bcon_0_1_2  cone_0_1_2_4_5  3.506525724297215
    bcon_0_1_2  cone_0_1_2_5_0  2.280474546632062
    bcon_0_1_2  cone_0_1_2_5_3  0.06493336261214644
    bcon_0_1_2  cone_0_1_2_5_4  0.029414728339691276
    bcon_0_1_2  cone_0_1_2_5_5  2.571
    bcon_0_1_2  cone_0_1_2_6_0  1.87784660246918
    bcon_0_1_2  cone_0_1_2_6_1  0.06493336261214688
    bcon_0_1_2  cone_0_1_2_6_2  0.029414728339691276
    bcon_0_1_2  cone_0_1_2_6_3  0.23042506435857169
    bcon_0_1_2  cone_0_1_2_6_4  0.6542658484543877
    bcon_0_1_2  cone_0_1_2_6_5  3.2115257242972155
    bcon_0_1_2  cone_0_1_2_7_0  1.031
    bcon_0_1_2  cone_0_1_2_7_1  0.2304250643585739
    bcon_0_1_2  cone_0_1_2_7_2  0.6542658484543851
    bcon_0_1_2  cone_0_1_2_7_3  0.8593292118212124
    bcon_0_1_2  cone_0_1_2_7_4  0.8316404251288336
    bcon_0_1_2  cone_0_1_2_7_5  3.0504745466320635
    bcon_0_1_2  cone_0_1_2_8_0  2.1728466024691793
    bcon_0_1_2  cone_0_1_2_8_1  0.8593292118212119
    bcon_0_1_2  cone_0_1_2_8_2  0.8316404251288336
    bcon_0_1_2  cone_0_1_2_8_3  0.5730864334324579
    bcon_0_1_2  cone_0_1_2_8_4  0.10128726398550514
    bcon_0_1_2  cone_0_1_2_8_5  2.1310000000000002
    bcon_0_1_2  cone_0_1_2_9_0  2.7914295348648808
    bcon_0_1_2  cone_0_1_2_9_1  0.5730864334324579
    bcon_0_1_2  cone_0_1_2_9_2  0.1012872639855078
    bcon_0_1_2  cone_0_1_2_9_3  0.02427681057567943
    bcon_0_1_2  cone_0_1_2_9_4  0.3473032083370513
    bcon_0_1_2  cone_0_1_2_9_5  2.280474546632063
    bcon_0_1_2  cone_0_1_2_10_0  2.721
    bcon_0_1_2  cone_0_1_2_10_1  0.024276810575675878
    bcon_0_1_2  cone_0_1_2_10_2  0.3473032083370544
    bcon_0_1_2  cone_0_1_2_10_3  0.47247118201369087
    bcon_0_1_2  cone_0_1_2_10_4  0.39125074104938395
    bcon_0_1_2  cone_0_1_2_10_5  1.877846602469181
    bcon_0_1_2  cone_0_1_2_11_0  3.56142953486488
    bcon_0_1_2  cone_0_1_2_11_1  0.4724711820136904
    bcon_0_1_2  cone_0_1_2_11_2  0.39125074104938573
    bcon_0_1_2  cone_0_1_2_11_3  0.10917692427272785
    bcon_0_1_2  cone_0_1_2_11_5  1.031
    bcon_0_1_2  los_pick_0_1_0_2_0  -1
    bcon_0_1_2  los_pick_0_1_1_2_0  -1
    bcon_0_1_2  los_pick_0_1_2_2_0  -1
    bcon_0_1_2  front_pick_0_1_2  -1
    bcon_0_1_3  indeg_1_3  1
    bcon_0_1_3  outdeg_0_3  1
    bcon_0_1_3  cone_0_1_3_0_0  3.5065257242972145
    bcon_0_1_3  cone_0_1_3_0_1  0.10917692427272607
    bcon_0_1_3  cone_0_1_3_0_5  2.172846602469179
    bcon_0_1_3  cone_0_1_3_1_0  2.571
    bcon_0_1_3  cone_0_1_3_1_5  2.791429534864881
    bcon_0_1_3  cone_0_1_3_2_0  3.2115257242972155
    bcon_0_1_3  cone_0_1_3_2_5  2.7209999999999996
    bcon_0_1_3  cone_0_1_3_3_0  3.0504745466320617
    bcon_0_1_3  cone_0_1_3_3_5  3.561429534864881
    bcon_0_1_3  cone_0_1_3_4_0  2.1310000000000007
    bcon_0_1_3  cone_0_1_3_4_5  3.506525724297215
    bcon_0_1_3  cone_0_1_3_5_0  2.280474546632062
    bcon_0_1_3  cone_0_1_3_5_3  0.06493336261214644
    bcon_0_1_3  cone_0_1_3_5_4  0.029414728339691276
    bcon_0_1_3  cone_0_1_3_5_5  2.571
    bcon_0_1_3  cone_0_1_3_6_0  1.87784660246918
    bcon_0_1_3  cone_0_1_3_6_1  0.06493336261214688
    bcon_0_1_3  cone_0_1_3_6_2  0.029414728339691276
    bcon_0_1_3  cone_0_1_3_6_3  0.23042506435857169
    bcon_0_1_3  cone_0_1_3_6_4  0.6542658484543877
    bcon_0_1_3  cone_0_1_3_6_5  3.2115257242972155
    bcon_0_1_3  cone_0_1_3_7_0  1.031
    bcon_0_1_3  cone_0_1_3_7_1  0.2304250643585739
    bcon_0_1_3  cone_0_1_3_7_2  0.6542658484543851
    bcon_0_1_3  cone_0_1_3_7_3  0.8593292118212124
    bcon_0_1_3  cone_0_1_3_7_4  0.8316404251288336
    bcon_0_1_3  cone_0_1_3_7_5  3.0504745466320635
    bcon_0_1_3  cone_0_1_3_8_0  2.1728466024691793
    bcon_0_1_3  cone_0_1_3_8_1  0.8593292118212119
    bcon_0_1_3  cone_0_1_3_8_2  0.8316404251288336
    bcon_0_1_3  cone_0_1_3_8_3  0.5730864334324579
    bcon_0_1_3  cone_0_1_3_8_4  0.10128726398550514
    bcon_0_1_3  cone_0_1_3_8_5  2.1310000000000002
    bcon_0_1_3  cone_0_1_3_9_0  2.7914295348648808
    bcon_0_1_3  cone_0_1_3_9_1  0.5730864334324579
    bcon_0_1_3  cone_0_1_3_9_2  0.1012872639855078
    bcon_0_1_3  cone_0_1_3_9_3  0.02427681057567943
    bcon_0_1_3  cone_0_1_3_9_4  0.3473032083370513
    bcon_0_1_3  cone_0_1_3_9_5  2.280474546632063
    bcon_0_1_3  cone_0_1_3_10_0  2.721
    bcon_0_1_3  cone_0_1_3_10_1  0.024276810575675878
    bcon_0_1_3  cone_0_1_3_10_2  0.3473032083370544
    bcon_0_1_3  cone_0_1_3_10_3  0.47247118201369087
    bcon_0_1_3  cone_0_1_3_10_4  0.39125074104938395
    bcon_0_1_3  cone_0_1_3_10_5  1.877846602469181
    bcon_0_1_3  cone_0_1_3_11_0  3.56142953486488
    bcon_0_1_3  cone_0_1_3_11_1  0.4724711820136904
    bcon_0_1_3  cone_0_1_3_11_2  0.39125074104938573
    bcon_0_1_3  cone_0_1_3_11_3  0.10917692427272785
    bcon_0_1_3  cone_0_1_3_11_5  1.031
    bcon_0_1_3  los_pick_0_1_0_3_0  -1
    bcon_0_1_3  los_pick_0_1_1_3_0  -1
    bcon_0_1_3  los_pick_0_1_2_3_0  -1
    bcon_0_1_3  front_pick_0_1_3  -1
    bcon_0_2_0  indeg_2_0  1
    bcon_0_2_0  outdeg_0_0  1
    bcon_0_2_0  cone_0_2_0_8_0  0.10134020947364175
    bcon_0_2_0  los_pick_0_2_0_0_0  -1
    bcon_0_2_0  los_pick_0_2_1_0_0  -1
    bcon_0_2_0  los_pick_0_2_2_0_0  -1
    bcon_0_2_1  indeg_2_1  1
    bcon_0_2_1  outdeg_0_1  1
    bcon_0_2_1  cone_0_2_1_0_0  3.5065257242972145
    bcon_0_2_1  cone_0_2_1_0_1  0.10917692427272607
    bcon_0_2_1  cone_0_2_1_0_5  2.172846602469179
    bcon_0_2_1  cone_0_2_1_1_0  2.571
    bcon_0_2_1  cone_0_2_1_1_5  2.791429534864881
    bcon_0_2_1  cone_0_2_1_2_0  3.2115257242972155
    bcon_0_2_1  cone_0_2_1_2_5  2.7209999999999996
    bcon_0_2_1  cone_0_2_1_3_0  3.0504745466320617
    bcon_0_2_1  cone_0_2_1_3_5  3.561429534864881
    bcon_0_2_1  cone_0_2_1_4_0  2.1310000000000007
    bcon_0_2_1  cone_0_2_1_4_5  3.506525724297215
    bcon_0_2_1  cone_0_2_1_5_0  2.280474546632062
    bcon_0_2_1  cone_0_2_1_5_3  0.06493336261214644
    bcon_0_2_1  cone_0_2_1_5_4  0.029414728339691276
    bcon_0_2_1  cone_0_2_1_5_5  2.571
    bcon_0_2_1  cone_0_2_1_6_0  1.87784660246918
    bcon_0_2_1  cone_0_2_1_6_1  0.06493336261214688
    bcon_0_2_1  cone_0_2_1_6_2  0.029414728339691276
    bcon_0_2_1  cone_0_2_1_6_3  0.23042506435857169
    bcon_0_2_1  cone_0_2_1_6_4  0.6542658484543877
    bcon_0_2_1  cone_0_2_1_6_5  3.2115257242972155
    bcon_0_2_1  cone_0_2_1_7_0  1.031
    bcon_0_2_1  cone_0_2_1_7_1  0.2304250643585739
    bcon_0_2_1  cone_0_2_1_7_2  0.6542658484543851
    bcon_0_2_1  cone_0_2_1_7_3  0.8593292118212124
    bcon_0_2_1  cone_0_2_1_7_4  0.8316404251288336
    bcon_0_2_1  cone_0_2_1_7_5  3.0504745466320635
    bcon_0_2_1  cone_0_2_1_8_0  2.1728466024691793
    bcon_0_2_1  cone_0_2_1_8_1  0.8593292118212119
    bcon_0_2_1  cone_0_2_1_8_2  0.8316404251288336
    bcon_0_2_1  cone_0_2_1_8_3  0.5730864334324579
    bcon_0_2_1  cone_0_2_1_8_4  0.10128726398550514
    bcon_0_2_1  cone_0_2_1_8_5  2.1310000000000002
    bcon_0_2_1  cone_0_2_1_9_0  2.7914295348648808
    bcon_0_2_1  cone_0_2_1_9_1  0.5730864334324579
    bcon_0_2_1  cone_0_2_1_9_2  0.1012872639855078
    bcon_0_2_1  cone_0_2_1_9_3  0.02427681057567943
    bcon_0_2_1  cone_0_2_1_9_4  0.3473032083370513
    bcon_0_2_1  cone_0_2_1_9_5  2.280474546632063
    bcon_0_2_1  cone_0_2_1_10_0  2.721
    bcon_0_2_1  cone_0_2_1_10_1  0.024276810575675878
    bcon_0_2_1  cone_0_2_1_10_2  0.3473032083370544
    bcon_0_2_1  cone_0_2_1_10_3  0.47247118201369087
    bcon_0_2_1  cone_0_2_1_10_4  0.39125074104938395
    bcon_0_2_1  cone_0_2_1_10_5  1.877846602469181
    bcon_0_2_1  cone_0_2_1_11_0  3.56142953486488
    bcon_0_2_1  cone_0_2_1_11_1  0.4724711820136904
    bcon_0_2_1  cone_0_2_1_11_2  0.39125074104938573
    bcon_0_2_1  cone_0_2_1_11_3  0.10917692427272785
    bcon_0_2_1  cone_0_2_1_11_5  1.031
    bcon_0_2_1  los_pick_0_2_0_1_0  -1
    bcon_0_2_1  los_pick_0_2_1_1_0  -1
    bcon_0_2_1  los_pick_0_2_2_1_0  -1
    bcon_0_2_2  indeg_2_2  1
    bcon_0_2_2  outdeg_0_2  1
    bcon_0_2_2  cone_0_2_2_0_0  3.5065257242972145
    bcon_0_2_2  cone_0_2_2_0_1  0.10917692427272607
    bcon_0_2_2  cone_0_2_2_0_5  2.172846602469179
    bcon_0_2_2  cone_0_2_2_1_0  2.571
    bcon_0_2_2  cone_0_2_2_1_5  2.791429534864881
    bcon_0_2_2  cone_0_2_2_2_0  3.2115257242972155
    bcon_0_2_2  cone_0_2_2_2_5  2.7209999999999996
    bcon_0_2_2  cone_0_2_2_3_0  3.0504745466320617
    bcon_0_2_2  cone_0_2_2_3_5  3.561429534864881
    bcon_0_2_2  cone_0_2_2_4_0  2.1310000000000007
    bcon_0_2_2  cone_0_2_2_4_5  3.506525724297215
    bcon_0_2_2  cone_0_2_2_5_0  2.280474546632062
    bcon_0_2_2  cone_0_2_2_5_3  0.06493336261214644
    bcon_0_2_2  cone_0_2_2_5_4  0.029414728339691276
    bcon_0_2_2  cone_0_2_2_5_5  2.571
    bcon_0_2_2  cone_0_2_2_6_0  1.87784660246918
    bcon_0_2_2  cone_0_2_2_6_1  0.06493336261214688
    bcon_0_2_2  cone_0_2_2_6_2  0.029414728339691276
    bcon_0_2_2  cone_0_2_2_6_3  0.23042506435857169
    bcon_0_2_2  cone_0_2_2_6_4  0.6542658484543877
    bcon_0_2_2  cone_0_2_2_6_5  3.2115257242972155
    bcon_0_2_2  cone_0_2_2_7_0  1.031
    bcon_0_2_2  cone_0_2_2_7_1  0.2304250643585739
    bcon_0_2_2  cone_0_2_2_7_2  0.6542658484543851
    bcon_0_2_2  cone_0_2_2_7_3  0.8593292118212124
    bcon_0_2_2  cone_0_2_2_7_4  0.8316404251288336
    bcon_0_2_2  cone_0_2_2_7_5  3.0504745466320635
    bcon_0_2_2  cone_0_2_2_8_0  2.1728466024691793
    bcon_0_2_2  cone_0_2_2_8_1  0.8593292118212119
    bcon_0_2_2  cone_0_2_2_8_2  0.8316404251288336
    bcon_0_2_2  cone_0_2_2_8_3  0.5730864334324579
    bcon_0_2_2  cone_0_2_2_8_4  0.10128726398550514
    bcon_0_2_2  cone_0_2_2_8_5  2.1310000000000002
    bcon_0_2_2  cone_0_2_2_9_0  2.7914295348648808
    bcon_0_2_2  cone_0_2_2_9_1  0.5730864334324579
    bcon_0_2_2  cone_0_2_2_9_2  0.1012872639855078
    bcon_0_2_2  cone_0_2_2_9_3  0.02427681057567943
    bcon_0_2_2  cone_0_2_2_9_4  0.3473032083370513
    bcon_0_2_2  cone_0_2_2_9_5  2.280474546632063
    bcon_0_2_2  cone_0_2_2_10_0  2.721
    bcon_0_2_2  cone_0_2_2_10_1  0.024276810575675878
    bcon_0_2_2  cone_0_2_2_10_2  0.3473032083370544
    bcon_0_2_2  cone_0_2_2_10_3  0.47247118201369087
    bcon_0_2_2  cone_0_2_2_10_4  0.39125074104938395
    bcon_0_2_2  cone_0_2_2_10_5  1.877846602469181
    bcon_0_2_2  cone_0_2_2_11_0  3.56142953486488
    bcon_0_2_2  cone_0_2_2_11_1  0.4724711820136904
    bcon_0_2_2  cone_0_2_2_11_2  0.39125074104938573
    bcon_0_2_2  cone_0_2_2_11_3  0.10917692427272785
    bcon_0_2_2  cone_0_2_2_11_5  1.031
    bcon_0_2_2  los_pick_0_2_0_2_0  -1
    bcon_0_2_2  los_pick_0_2_1_2_0  -1
    bcon_0_2_2  los_pick_0_2_2_2_0  -1
    bcon_0_2_3  indeg_2_3  1
    bcon_0_2_3  outdeg_0_3  1
    bcon_0_2_3  cone_0_2_3_0_0  3.5065257242972145
    bcon_0_2_3  cone_0_2_3_0_1  0.10917692427272607
    bcon_0_2_3  cone_0_2_3_0_5  2.172846602469179
    bcon_0_2_3  cone_0_2_3_1_0  2.571
    bcon_0_2_3  cone_0_2_3_1_5  2.791429534864881
    bcon_0_2_3  cone_0_2_3_2_0  3.2115257242972155
    bcon_0_2_3  cone_0_2_3_2_5  2.7209999999999996
    bcon_0_2_3  cone_0_2_3_3_0  3.0504745466320617
    bcon_0_2_3  cone_0_2_3_3_5  3.561429534864881
    bcon_0_2_3  cone_0_2_3_4_0  2.1310000000000007
    bcon_0_2_3  cone_0_2_3_4_5  3.506525724297215
    bcon_0_2_3  cone_0_2_3_5_0  2.280474546632062
    bcon_0_2_3  cone_0_2_3_5_3  0.06493336261214644
    bcon_0_2_3  cone_0_2_3_5_4  0.029414728339691276
    bcon_0_2_3  cone_0_2_3_5_5  2.571
    bcon_0_2_3  cone_0_2_3_6_0  1.87784660246918
    bcon_0_2_3  cone_0_2_3_6_1  0.06493336261214688
    bcon_0_2_3  cone_0_2_3_6_2  0.029414728339691276
    bcon_0_2_3  cone_0_2_3_6_3  0.23042506435857169
    bcon_0_2_3  cone_0_2_3_6_4  0.6542658484543877
    bcon_0_2_3  cone_0_2_3_6_5  3.2115257242972155
    bcon_0_2_3  cone_0_2_3_7_0  1.031
    bcon_0_2_3  cone_0_2_3_7_1  0.2304250643585739
    bcon_0_2_3  cone_0_2_3_7_2  0.6542658484543851
    bcon_0_2_3  cone_0_2_3_7_3  0.8593292118212124
    bcon_0_2_3  cone_0_2_3_7_4  0.8316404251288336
    bcon_0_2_3  cone_0_2_3_7_5  3.0504745466320635
    bcon_0_2_3  cone_0_2_3_8_0  2.1728466024691793
    bcon_0_2_3  cone_0_2_3_8_1  0.8593292118212119
    bcon_0_2_3  cone_0_2_3_8_2  0.8316404251288336
    bcon_0_2_3  cone_0_2_3_8_3  0.5730864334324579
    bcon_0_2_3  cone_0_2_3_8_4  0.10128726398550514
    bcon_0_2_3  cone_0_2_3_8_5  2.1310000000000002
    bcon_0_2_3  cone_0_2_3_9_0  2.7914295348648808
    bcon_0_2_3  cone_0_2_3_9_1  0.5730864334324579
    bcon_0_2_3  cone_0_2_3_9_2  0.1012872639855078
    bcon_0_2_3  cone_0_2_3_9_3  0.02427681057567943
    bcon_0_2_3  cone_0_2_3_9_4  0.3473032083370513
    bcon_0_2_3  cone_0_2_3_9_5  2.280474546632063
    bcon_0_2_3  cone_0_2_3_10_0  2.721
    bcon_0_2_3  cone_0_2_3_10_1  0.024276810575675878
    bcon_0_2_3  cone_0_2_3_10_2  0.3473032083370544
    bcon_0_2_3  cone_0_2_3_10_3  0.47247118201369087
    bcon_0_2_3  cone_0_2_3_10_4  0.39125074104938395
    bcon_0_2_3  cone_0_2_3_10_5  1.877846602469181
    bcon_0_2_3  cone_0_2_3_11_0  3.56142953486488
    bcon_0_2_3  cone_0_2_3_11_1  0.4724711820136904
    bcon_0_2_3  cone_0_2_3_11_2  0.39125074104938573
    bcon_0_2_3  cone_0_2_3_11_3  0.10917692427272785
    bcon_0_2_3  cone_0_2_3_11_5  1.031
    bcon_0_2_3  los_pick_0_2_0_3_0  -1
    bcon_0_2_3  los_pick_0_2_1_3_0  -1
    bcon_0_2_3  los_pick_0_2_2_3_0  -1
    bcon_1_2_0  indeg_2_0  1
    bcon_1_2_0  outdeg_1_0  1
    bcon_1_2_0  cone_dt_1_2_0_6_5  0.060600007505598186
    bcon_1_2_0  los_pick_1_2_0_0_0  -1
    bcon_1_2_0  los_pick_1_2_1_0_0  -1
    bcon_1_2_0  los_pick_1_2_2_0_0  -1
    bcon_1_2_1  indeg_2_1  1
    bcon_1_2_1  outdeg_1_1  1
    bcon_1_2_1  cone_1_2_1_0_0  5.164372326766395
    bcon_1_2_1  cone_1_2_1_0_1  2.730155898731542
    bcon_1_2_1  cone_1_2_1_0_2  2.2309329363343866
    bcon_1_2_1  cone_1_2_1_0_3  2.2309329363343844
    bcon_1_2_1  cone_1_2_1_0_4  2.730155898731543
    bcon_1_2_1  cone_1_2_1_0_5  5.1643723267663955
    bcon_1_2_1  cone_1_2_1_1_0  3.382
    bcon_1_2_1  cone_1_2_1_1_1  2.230932936334388
    bcon_1_2_1  cone_1_2_1_1_2  2.7301558987315424
    bcon_1_2_1  cone_1_2_1_1_3  2.8691329640438363
    bcon_1_2_1  cone_1_2_1_1_4  2.6383930749406908
    bcon_1_2_1  cone_1_2_1_1_5  5.621904081496943
    bcon_1_2_1  cone_1_2_1_2_0  5.164372326766395
    bcon_1_2_1  cone_1_2_1_2_1  2.8691329640438363
    bcon_1_2_1  cone_1_2_1_2_2  2.6383930749406925
    bcon_1_2_1  cone_1_2_1_2_3  2.053660773548796
    bcon_1_2_1  cone_1_2_1_2_4  1.1547845998921837
    bcon_1_2_1  cone_1_2_1_2_5  4.632000000000001
    bcon_1_2_1  cone_1_2_1_3_0  5.621904081496943
    bcon_1_2_1  cone_1_2_1_3_1  2.053660773548796
    bcon_1_2_1  cone_1_2_1_3_2  1.1547845998921837
    bcon_1_2_1  cone_1_2_1_3_3  1.1547845998921855
    bcon_1_2_1  cone_1_2_1_3_4  2.053660773548796
    bcon_1_2_1  cone_1_2_1_3_5  5.621904081496944
    bcon_1_2_1  cone_1_2_1_4_0  4.632000000000001
    bcon_1_2_1  cone_1_2_1_4_1  1.1547845998921895
    bcon_1_2_1  cone_1_2_1_4_2  2.0536607735487964
    bcon_1_2_1  cone_1_2_1_4_3  2.6383930749406934
    bcon_1_2_1  cone_1_2_1_4_4  2.8691329640438363
    bcon_1_2_1  cone_1_2_1_4_5  5.1643723267663955
    bcon_1_2_1  cone_1_2_1_5_0  5.621904081496943
    bcon_1_2_1  cone_1_2_1_5_1  2.6383930749406943
    bcon_1_2_1  cone_1_2_1_5_2  2.8691329640438346
    bcon_1_2_1  cone_1_2_1_5_3  2.7301558987315433
    bcon_1_2_1  cone_1_2_1_5_4  2.2309329363343795
    bcon_1_2_1  cone_1_2_1_5_5  3.382
    bcon_1_2_1  cone_1_2_1_6_0  5.1643723267663955
    bcon_1_2_1  cone_1_2_1_6_1  2.7301558987315437
    bcon_1_2_1  cone_1_2_1_6_2  2.2309329363343813
    bcon_1_2_1  cone_1_2_1_6_3  2.2309329363343857
    bcon_1_2_1  cone_1_2_1_6_4  2.7301558987315446
    bcon_1_2_1  cone_1_2_1_6_5  5.1643723267663955
    bcon_1_2_1  cone_1_2_1_7_0  3.382
    bcon_1_2_1  cone_1_2_1_7_1  2.2309329363343884
    bcon_1_2_1  cone_1_2_1_7_2  2.730155898731542
    bcon_1_2_1  cone_1_2_1_7_3  2.8691329640438363
    bcon_1_2_1  cone_1_2_1_7_4  2.63839307494069
    bcon_1_2_1  cone_1_2_1_7_5  5.621904081496943
    bcon_1_2_1  cone_1_2_1_8_0  5.1643723267663955
    bcon_1_2_1  cone_1_2_1_8_1  2.8691329640438363
    bcon_1_2_1  cone_1_2_1_8_2  2.63839307494069
    bcon_1_2_1  cone_1_2_1_8_3  2.0536607735488004
    bcon_1_2_1  cone_1_2_1_8_4  1.1547845998921815
    bcon_1_2_1  cone_1_2_1_8_5  4.632000000000001
    bcon_1_2_1  cone_1_2_1_9_0  5.621904081496943
    bcon_1_2_1  cone_1_2_1_9_1  2.053660773548801
    bcon_1_2_1  cone_1_2_1_9_2  1.1547845998921868
    bcon_1_2_1  cone_1_2_1_9_3  1.1547845998921904
    bcon_1_2_1  cone_1_2_1_9_4  2.05366077354879
    bcon_1_2_1  cone_1_2_1_9_5  5.621904081496942
    bcon_1_2_1  cone_1_2_1_10_0  4.632000000000001
    bcon_1_2_1  cone_1_2_1_10_1  1.1547845998921829
    bcon_1_2_1  cone_1_2_1_10_2  2.053660773548799
    bcon_1_2_1  cone_1_2_1_10_3  2.6383930749406908
    bcon_1_2_1  cone_1_2_1_10_4  2.8691329640438354
    bcon_1_2_1  cone_1_2_1_10_5  5.164372326766397
    bcon_1_2_1  cone_1_2_1_11_0  5.621904081496942
    bcon_1_2_1  cone_1_2_1_11_1  2.638393074940694
    bcon_1_2_1  cone_1_2_1_11_2  2.8691329640438354
    bcon_1_2_1  cone_1_2_1_11_3  2.7301558987315433
    bcon_1_2_1  cone_1_2_1_11_4  2.230932936334384
    bcon_1_2_1  cone_1_2_1_11_5  3.3819999999999997
    bcon_1_2_1  cone_dt_1_2_1_0_0  5.39516071001526
    bcon_1_2_1  cone_dt_1_2_1_0_1  2.941321677140748
    bcon_1_2_1  cone_dt_1_2_1_0_2  2.38118338402036
    bcon_1_2_1  cone_dt_1_2_1_0_3  2.38118338402036
    bcon_1_2_1  cone_dt_1_2_1_0_4  2.9413216771407473
    bcon_1_2_1  cone_dt_1_2_1_0_5  5.39516071001526
    bcon_1_2_1  cone_dt_1_2_1_1_0  3.492
    bcon_1_2_1  cone_dt_1_2_1_1_1  2.38118338402036
    bcon_1_2_1  cone_dt_1_2_1_1_2  2.941321677140748
    bcon_1_2_1  cone_dt_1_2_1_1_3  3.111830837912822
    bcon_1_2_1  cone_dt_1_2_1_1_4  2.8810909488096783
    bcon_1_2_1  cone_dt_1_2_1_1_5  5.852692464745808
    bcon_1_2_1  cone_dt_1_2_1_2_0  5.39516071001526
    bcon_1_2_1  cone_dt_1_2_1_2_1  3.111830837912822
    bcon_1_2_1  cone_dt_1_2_1_2_2  2.8810909488096783
    bcon_1_2_1  cone_dt_1_2_1_2_3  2.2648265519580004
    bcon_1_2_1  cone_dt_1_2_1_2_4  1.3050350475781642
    bcon_1_2_1  cone_dt_1_2_1_2_5  4.742000000000001
    bcon_1_2_1  cone_dt_1_2_1_3_0  5.852692464745807
    bcon_1_2_1  cone_dt_1_2_1_3_1  2.2648265519580013
    bcon_1_2_1  cone_dt_1_2_1_3_2  1.3050350475781616
    bcon_1_2_1  cone_dt_1_2_1_3_3  1.3050350475781607
    bcon_1_2_1  cone_dt_1_2_1_3_4  2.2648265519580035
    bcon_1_2_1  cone_dt_1_2_1_3_5  5.852692464745808
    bcon_1_2_1  cone_dt_1_2_1_4_0  4.742000000000001
    bcon_1_2_1  cone_dt_1_2_1_4_1  1.3050350475781616
    bcon_1_2_1  cone_dt_1_2_1_4_2  2.264826551958001
    bcon_1_2_1  cone_dt_1_2_1_4_3  2.881090948809677
    bcon_1_2_1  cone_dt_1_2_1_4_4  3.111830837912821
    bcon_1_2_1  cone_dt_1_2_1_4_5  5.3951607100152605
    bcon_1_2_1  cone_dt_1_2_1_5_0  5.852692464745808
    bcon_1_2_1  cone_dt_1_2_1_5_1  2.8810909488096788
    bcon_1_2_1  cone_dt_1_2_1_5_2  3.1118308379128203
    bcon_1_2_1  cone_dt_1_2_1_5_3  2.9413216771407473
    bcon_1_2_1  cone_dt_1_2_1_5_4  2.381183384020361
    bcon_1_2_1  cone_dt_1_2_1_5_5  3.492
    bcon_1_2_1  cone_dt_1_2_1_6_0  5.39516071001526
    bcon_1_2_1  cone_dt_1_2_1_6_1  2.9413216771407473
    bcon_1_2_1  cone_dt_1_2_1_6_2  2.381183384020361
    bcon_1_2_1  cone_dt_1_2_1_6_3  2.381183384020361
    bcon_1_2_1  cone_dt_1_2_1_6_4  2.941321677140748
    bcon_1_2_1  cone_dt_1_2_1_6_5  5.39516071001526
    bcon_1_2_1  cone_dt_1_2_1_7_0  3.4920000000000004
    bcon_1_2_1  cone_dt_1_2_1_7_1  2.381183384020361
    bcon_1_2_1  cone_dt_1_2_1_7_2  2.941321677140748
    bcon_1_2_1  cone_dt_1_2_1_7_3  3.1118308379128212
    bcon_1_2_1  cone_dt_1_2_1_7_4  2.8810909488096774
    bcon_1_2_1  cone_dt_1_2_1_7_5  5.852692464745809
    bcon_1_2_1  cone_dt_1_2_1_8_0  5.395160710015258
    bcon_1_2_1  cone_dt_1_2_1_8_1  3.1118308379128212
    bcon_1_2_1  cone_dt_1_2_1_8_2  2.8810909488096774
    bcon_1_2_1  cone_dt_1_2_1_8_3  2.2648265519580004
    bcon_1_2_1  cone_dt_1_2_1_8_4  1.3050350475781616
    bcon_1_2_1  cone_dt_1_2_1_8_5  4.742000000000001
    bcon_1_2_1  cone_dt_1_2_1_9_0  5.852692464745808
    bcon_1_2_1  cone_dt_1_2_1_9_1  2.2648265519580018
    bcon_1_2_1  cone_dt_1_2_1_9_2  1.3050350475781651
    bcon_1_2_1  cone_dt_1_2_1_9_3  1.3050350475781616
    bcon_1_2_1  cone_dt_1_2_1_9_4  2.2648265519579973
    bcon_1_2_1  cone_dt_1_2_1_9_5  5.852692464745807
    bcon_1_2_1  cone_dt_1_2_1_10_0  4.742000000000001
    bcon_1_2_1  cone_dt_1_2_1_10_1  1.3050350475781616
    bcon_1_2_1  cone_dt_1_2_1_10_2  2.264826551957999
    bcon_1_2_1  cone_dt_1_2_1_10_3  2.8810909488096774
    bcon_1_2_1  cone_dt_1_2_1_10_4  3.1118308379128203
    bcon_1_2_1  cone_dt_1_2_1_10_5  5.3951607100152605
    bcon_1_2_1  cone_dt_1_2_1_11_0  5.852692464745807
    bcon_1_2_1  cone_dt_1_2_1_11_1  2.8810909488096756
    bcon_1_2_1  cone_dt_1_2_1_11_2  3.11183083791282
    bcon_1_2_1  cone_dt_1_2_1_11_3  2.9413216771407478
    bcon_1_2_1  cone_dt_1_2_1_11_4  2.381183384020363
    bcon_1_2_1  cone_dt_1_2_1_11_5  3.4920000000000004
    bcon_1_2_1  los_pick_1_2_0_1_0  -1
    bcon_1_2_1  los_pick_1_2_1_1_0  -1
    bcon_1_2_1  los_pick_1_2_2_1_0  -1
    bcon_1_2_2  indeg_2_2  1
    bcon_1_2_2  outdeg_1_2  1
    bcon_1_2_2  cone_1_2_2_0_0  5.164372326766395
    bcon_1_2_2  cone_1_2_2_0_1  2.730155898731542
    bcon_1_2_2  cone_1_2_2_0_2  2.2309329363343866
    bcon_1_2_2  cone_1_2_2_0_3  2.2309329363343844
    bcon_1_2_2  cone_1_2_2_0_4  2.730155898731543
    bcon_1_2_2  cone_1_2_2_0_5  5.1643723267663955
    bcon_1_2_2  cone_1_2_2_1_0  3.382
    bcon_1_2_2  cone_1_2_2_1_1  2.230932936334388
    bcon_1_2_2  cone_1_2_2_1_2  2.7301558987315424
    bcon_1_2_2  cone_1_2_2_1_3  2.8691329640438363
    bcon_1_2_2  cone_1_2_2_1_4  2.6383930749406908
    bcon_1_2_2  cone_1_2_2_1_5  5.621904081496943
    bcon_1_2_2  cone_1_2_2_2_0  5.164372326766395
    bcon_1_2_2  cone_1_2_2_2_1  2.8691329640438363
    bcon_1_2_2  cone_1_2_2_2_2  2.6383930749406925
    bcon_1_2_2  cone_1_2_2_2_3  2.053660773548796
    bcon_1_2_2  cone_1_2_2_2_4  1.1547845998921837
    bcon_1_2_2  cone_1_2_2_2_5  4.632000000000001
    bcon_1_2_2  cone_1_2_2_3_0  5.621904081496943
    bcon_1_2_2  cone_1_2_2_3_1  2.053660773548796
    bcon_1_2_2  cone_1_2_2_3_2  1.1547845998921837
    bcon_1_2_2  cone_1_2_2_3_3  1.1547845998921855
    bcon_1_2_2  cone_1_2_2_3_4  2.053660773548796
    bcon_1_2_2  cone_1_2_2_3_5  5.621904081496944
    bcon_1_2_2  cone_1_2_2_4_0  4.632000000000001
    bcon_1_2_2  cone_1_2_2_4_1  1.1547845998921895
    bcon_1_2_2  cone_1_2_2_4_2  2.0536607735487964
    bcon_1_2_2  cone_1_2_2_4_3  2.6383930749406934
    bcon_1_2_2  cone_1_2_2_4_4  2.8691329640438363
    bcon_1_2_2  cone_1_2_2_4_5  5.1643723267663955
    bcon_1_2_2  cone_1_2_2_5_0  5.621904081496943
    bcon_1_2_2  cone_1_2_2_5_1  2.6383930749406943
    bcon_1_2_2  cone_1_2_2_5_2  2.8691329640438346
    bcon_1_2_2  cone_1_2_2_5_3  2.7301558987315433
    bcon_1_2_2  cone_1_2_2_5_4  2.2309329363343795
    bcon_1_2_2  cone_1_2_2_5_5  3.382
    bcon_1_2_2  cone_1_2_2_6_0  5.1643723267663955
    bcon_1_2_2  cone_1_2_2_6_1  2.7301558987315437
    bcon_1_2_2  cone_1_2_2_6_2  2.2309329363343813
    bcon_1_2_2  cone_1_2_2_6_3  2.2309329363343857
    bcon_1_2_2  cone_1_2_2_6_4  2.7301558987315446
    bcon_1_2_2  cone_1_2_2_6_5  5.1643723267663955
    bcon_1_2_2  cone_1_2_2_7_0  3.382
    bcon_1_2_2  cone_1_2_2_7_1  2.2309329363343884
    bcon_1_2_2  cone_1_2_2_7_2  2.730155898731542
    bcon_1_2_2  cone_1_2_2_7_3  2.8691329640438363
    bcon_1_2_2  cone_1_2_2_7_4  2.63839307494069
    bcon_1_2_2  cone_1_2_2_7_5  5.621904081496943
    bcon_1_2_2  cone_1_2_2_8_0  5.1643723267663955
    bcon_1_2_2  cone_1_2_2_8_1  2.8691329640438363
    bcon_1_2_2  cone_1_2_2_8_2  2.63839307494069
    bcon_1_2_2  cone_1_2_2_8_3  2.0536607735488004
    bcon_1_2_2  cone_1_2_2_8_4  1.1547845998921815
    bcon_1_2_2  cone_1_2_2_8_5  4.632000000000001
    bcon_1_2_2  cone_1_2_2_9_0  5.621904081496943
    bcon_1_2_2  cone_1_2_2_9_1  2.053660773548801
    bcon_1_2_2  cone_1_2_2_9_2  1.1547845998921868
    bcon_1_2_2  cone_1_2_2_9_3  1.1547845998921904
    bcon_1_2_2  cone_1_2_2_9_4  2.05366077354879
    bcon_1_2_2  cone_1_2_2_9_5  5.621904081496942
    bcon_1_2_2  cone_1_2_2_10_0  4.632000000000001
    bcon_1_2_2  cone_1_2_2_10_1  1.1547845998921829
    bcon_1_2_2  cone_1_2_2_10_2  2.053660773548799
    bcon_1_2_2  cone_1_2_2_10_3  2.6383930749406908
    bcon_1_2_2  cone_1_2_2_10_4  2.8691329640438354
    bcon_1_2_2  cone_1_2_2_10_5  5.164372326766397
    bcon_1_2_2  cone_1_2_2_11_0  5.621904081496942
    bcon_1_2_2  cone_1_2_2_11_1  2.638393074940694
    bcon_1_2_2  cone_1_2_2_11_2  2.8691329640438354
    bcon_1_2_2  cone_1_2_2_11_3  2.7301558987315433
    bcon_1_2_2  cone_1_2_2_11_4  2.230932936334384
    bcon_1_2_2  cone_1_2_2_11_5  3.3819999999999997
    bcon_1_2_2  cone_dt_1_2_2_0_0  5.39516071001526
    bcon_1_2_2  cone_dt_1_2_2_0_1  2.941321677140748
    bcon_1_2_2  cone_dt_1_2_2_0_2  2.38118338402036
    bcon_1_2_2  cone_dt_1_2_2_0_3  2.38118338402036
    bcon_1_2_2  cone_dt_1_2_2_0_4  2.9413216771407473
    bcon_1_2_2  cone_dt_1_2_2_0_5  5.39516071001526
    bcon_1_2_2  cone_dt_1_2_2_1_0  3.492
    bcon_1_2_2  cone_dt_1_2_2_1_1  2.38118338402036
    bcon_1_2_2  cone_dt_1_2_2_1_2  2.941321677140748
    bcon_1_2_2  cone_dt_1_2_2_1_3  3.111830837912822
    bcon_1_2_2  cone_dt_1_2_2_1_4  2.8810909488096783
    bcon_1_2_2  cone_dt_1_2_2_1_5  5.852692464745808
    bcon_1_2_2  cone_dt_1_2_2_2_0  5.39516071001526
    bcon_1_2_2  cone_dt_1_2_2_2_1  3.111830837912822
    bcon_1_2_2  cone_dt_1_2_2_2_2  2.8810909488096783
    bcon_1_2_2  cone_dt_1_2_2_2_3  2.2648265519580004
    bcon_1_2_2  cone_dt_1_2_2_2_4  1.3050350475781642
    bcon_1_2_2  cone_dt_1_2_2_2_5  4.742000000000001
    bcon_1_2_2  cone_dt_1_2_2_3_0  5.852692464745807
    bcon_1_2_2  cone_dt_1_2_2_3_1  2.2648265519580013
    bcon_1_2_2  cone_dt_1_2_2_3_2  1.3050350475781616
    bcon_1_2_2  cone_dt_1_2_2_3_3  1.3050350475781607
    bcon_1_2_2  cone_dt_1_2_2_3_4  2.2648265519580035
    bcon_1_2_2  cone_dt_1_2_2_3_5  5.852692464745808
    bcon_1_2_2  cone_dt_1_2_2_4_0  4.742000000000001
    bcon_1_2_2  cone_dt_1_2_2_4_1  1.3050350475781616
    bcon_1_2_2  cone_dt_1_2_2_4_2  2.264826551958001
    bcon_1_2_2  cone_dt_1_2_2_4_3  2.881090948809677
    bcon_1_2_2  cone_dt_1_2_2_4_4  3.111830837912821
    bcon_1_2_2  cone_dt_1_2_2_4_5  5.3951607100152605
    bcon_1_2_2  cone_dt_1_2_2_5_0  5.852692464745808
    bcon_1_2_2  cone_dt_1_2_2_5_1  2.8810909488096788
    bcon_1_2_2  cone_dt_1_2_2_5_2  3.1118308379128203
    bcon_1_2_2  cone_dt_1_2_2_5_3  2.9413216771407473
    bcon_1_2_2  cone_dt_1_2_2_5_4  2.381183384020361
    bcon_1_2_2  cone_dt_1_2_2_5_5  3.492
    bcon_1_2_2  cone_dt_1_2_2_6_0  5.39516071001526
    bcon_1_2_2  cone_dt_1_2_2_6_1  2.9413216771407473
    bcon_1_2_2  cone_dt_1_2_2_6_2  2.381183384020361
    bcon_1_2_2  cone_dt_1_2_2_6_3  2.381183384020361
    bcon_1_2_2  cone_dt_1_2_2_6_4  2.941321677140748
    bcon_1_2_2  cone_dt_1_2_2_6_5  5.39516071001526
    bcon_1_2_2  cone_dt_1_2_2_7_0  3.4920000000000004
    bcon_1_2_2  cone_dt_1_2_2_7_1  2.381183384020361
    bcon_1_2_2  cone_dt_1_2_2_7_2  2.941321677140748
    bcon_1_2_2  cone_dt_1_2_2_7_3  3.1118308379128212
    bcon_1_2_2  cone_dt_1_2_2_7_4  2.8810909488096774
    bcon_1_2_2  cone_dt_1_2_2_7_5  5.852692464745809
    bcon_1_2_2  cone_dt_1_2_2_8_0  5.395160710015258
    bcon_1_2_2  cone_dt_1_2_2_8_1  3.1118308379128212
    bcon_1_2_2  cone_dt_1_2_2_8_2  2.8810909488096774
    bcon_1_2_2  cone_dt_1_2_2_8_3  2.2648265519580004
    bcon_1_2_2  cone_dt_1_2_2_8_4  1.3050350475781616
    bcon_1_2_2  cone_dt_1_2_2_8_5  4.742000000000001
    bcon_1_2_2  cone_dt_1_2_2_9_0  5.852692464745808
    bcon_1_2_2  cone_dt_1_2_2_9_1  2.2648265519580018
    bcon_1_2_2  cone_dt_1_2_2_9_2  1.3050350475781651
    bcon_1_2_2  cone_dt_1_2_2_9_3  1.3050350475781616
    bcon_1_2_2  cone_dt_1_2_2_9_4  2.2648265519579973
    bcon_1_2_2  cone_dt_1_2_2_9_5  5.852692464745807
    bcon_1_2_2  cone_dt_1_2_2_10_0  4.742000000000001
    bcon_1_2_2  cone_dt_1_2_2_10_1  1.3050350475781616
    bcon_1_2_2  cone_dt_1_2_2_10_2  2.264826551957999
    bcon_1_2_2  cone_dt_1_2_2_10_3  2.8810909488096774
    bcon_1_2_2  cone_dt_1_2_2_10_4  3.1118308379128203
    bcon_1_2_2  cone_dt_1_2_2_10_5  5.3951607100152605
    bcon_1_2_2  cone_dt_1_2_2_11_0  5.852692464745807
    bcon_1_2_2  cone_dt_1_2_2_11_1  2.8810909488096756
    bcon_1_2_2  cone_dt_1_2_2_11_2  3.11183083791282
    bcon_1_2_2  cone_dt_1_2_2_11_3  2.9413216771407478
    bcon_1_2_2  cone_dt_1_2_2_11_4  2.381183384020363
    bcon_1_2_2  cone_dt_1_2_2_11_5  3.4920000000000004
    bcon_1_2_2  los_pick_1_2_0_2_0  -1
    bcon_1_2_2  los_pick_1_2_1_2_0  -1
    bcon_1_2_2  los_pick_1_2_2_2_0  -1
    bcon_1_2_3  indeg_2_3  1
    bcon_1_2_3  outdeg_1_3  1
    bcon_1_2_3  cone_1_2_3_0_0  5.164372326766395
    bcon_1_2_3  cone_1_2_3_0_1  2.730155898731542
    bcon_1_2_3  cone_1_2_3_0_2  2.2309329363343866
    bcon_1_2_3  cone_1_2_3_0_3  2.2309329363343844
    bcon_1_2_3  cone_1_2_3_0_4  2.730155898731543
    bcon_1_2_3  cone_1_2_3_0_5  5.1643723267663955
    bcon_1_2_3  cone_1_2_3_1_0  3.382
    bcon_1_2_3  cone_1_2_3_1_1  2.230932936334388
    bcon_1_2_3  cone_1_2_3_1_2  2.7301558987315424
    bcon_1_2_3  cone_1_2_3_1_3  2.8691329640438363
    bcon_1_2_3  cone_1_2_3_1_4  2.6383930749406908
    bcon_1_2_3  cone_1_2_3_1_5  5.621904081496943
    bcon_1_2_3  cone_1_2_3_2_0  5.164372326766395
    bcon_1_2_3  cone_1_2_3_2_1  2.8691329640438363
    bcon_1_2_3  cone_1_2_3_2_2  2.6383930749406925
    bcon_1_2_3  cone_1_2_3_2_3  2.053660773548796
    bcon_1_2_3  cone_1_2_3_2_4  1.1547845998921837
    bcon_1_2_3  cone_1_2_3_2_5  4.632000000000001
    bcon_1_2_3  cone_1_2_3_3_0  5.621904081496943
    bcon_1_2_3  cone_1_2_3_3_1  2.053660773548796
    bcon_1_2_3  cone_1_2_3_3_2  1.1547845998921837
    bcon_1_2_3  cone_1_2_3_3_3  1.1547845998921855
    bcon_1_2_3  cone_1_2_3_3_4  2.053660773548796
    bcon_1_2_3  cone_1_2_3_3_5  5.621904081496944
    bcon_1_2_3  cone_1_2_3_4_0  4.632000000000001
    bcon_1_2_3  cone_1_2_3_4_1  1.1547845998921895
    bcon_1_2_3  cone_1_2_3_4_2  2.0536607735487964
    bcon_1_2_3  cone_1_2_3_4_3  2.6383930749406934
    bcon_1_2_3  cone_1_2_3_4_4  2.8691329640438363
    bcon_1_2_3  cone_1_2_3_4_5  5.1643723267663955
    bcon_1_2_3  cone_1_2_3_5_0  5.621904081496943
    bcon_1_2_3  cone_1_2_3_5_1  2.6383930749406943
    bcon_1_2_3  cone_1_2_3_5_2  2.8691329640438346
    bcon_1_2_3  cone_1_2_3_5_3  2.7301558987315433
    bcon_1_2_3  cone_1_2_3_5_4  2.2309329363343795
    bcon_1_2_3  cone_1_2_3_5_5  3.382
    bcon_1_2_3  cone_1_2_3_6_0  5.1643723267663955
    bcon_1_2_3  cone_1_2_3_6_1  2.7301558987315437
    bcon_1_2_3  cone_1_2_3_6_2  2.2309329363343813
    bcon_1_2_3  cone_1_2_3_6_3  2.2309329363343857
    bcon_1_2_3  cone_1_2_3_6_4  2.7301558987315446
    bcon_1_2_3  cone_1_2_3_6_5  5.1643723267663955
    bcon_1_2_3  cone_1_2_3_7_0  3.382
    bcon_1_2_3  cone_1_2_3_7_1  2.2309329363343884
    bcon_1_2_3  cone_1_2_3_7_2  2.730155898731542
    bcon_1_2_3  cone_1_2_3_7_3  2.8691329640438363
    bcon_1_2_3  cone_1_2_3_7_4  2.63839307494069
    bcon_1_2_3  cone_1_2_3_7_5  5.621904081496943
    bcon_1_2_3  cone_1_2_3_8_0  5.1643723267663955
    bcon_1_2_3  cone_1_2_3_8_1  2.8691329640438363
    bcon_1_2_3  cone_1_2_3_8_2  2.63839307494069
    bcon_1_2_3  cone_1_2_3_8_3  2.0536607735488004
    bcon_1_2_3  cone_1_2_3_8_4  1.1547845998921815
    bcon_1_2_3  cone_1_2_3_8_5  4.632000000000001
    bcon_1_2_3  cone_1_2_3_9_0  5.621904081496943
    bcon_1_2_3  cone_1_2_3_9_1  2.053660773548801
    bcon_1_2_3  cone_1_2_3_9_2  1.1547845998921868
    bcon_1_2_3  cone_1_2_3_9_3  1.1547845998921904
    bcon_1_2_3  cone_1_2_3_9_4  2.05366077354879
    bcon_1_2_3  cone_1_2_3_9_5  5.621904081496942
    bcon_1_2_3  cone_1_2_3_10_0  4.632000000000001
    bcon_1_2_3  cone_1_2_3_10_1  1.1547845998921829
    bcon_1_2_3  cone_1_2_3_10_2  2.053660773548799
    bcon_1_2_3  cone_1_2_3_10_3  2.6383930749406908
    bcon_1_2_3  cone_1_2_3_10_4  2.8691329640438354
    bcon_1_2_3  cone_1_2_3_10_5  5.164372326766397
    bcon_1_2_3  cone_1_2_3_11_0  5.621904081496942
    bcon_1_2_3  cone_1_2_3_11_1  2.638393074940694
    bcon_1_2_3  cone_1_2_3_11_2  2.8691329640438354
    bcon_1_2_3  cone_1_2_3_11_3  2.7301558987315433
    bcon_1_2_3  cone_1_2_3_11_4  2.230932936334384
    bcon_1_2_3  cone_1_2_3_11_5  3.3819999999999997
    bcon_1_2_3  los_pick_1_2_0_3_0  -1
    bcon_1_2_3  los_pick_1_2_1_3_0  -1
    bcon_1_2_3  los_pick_1_2_2_3_0  -1
    blos_0_1_0_0_6  los_pick_0_1_0_0_0  1
    blos_0_1_0_0_7  los_pick_0_1_0_0_0  1
    blos_0_1_0_0_8  los_pick_0_1_0_0_0  1
    blos_0_1_0_1_6  los_0_1_0_1_6_1  1.4310000000000005
    blos_0_1_0_1_6  los_dt_0_1_0_1_6_1  1.5960000000000005
    blos_0_1_0_1_6  los_pick_0_1_0_1_0  1
    blos_0_1_0_1_7  los_0_1_0_1_7_1  1.6597823528155322
    blos_0_1_0_1_7  los_dt_0_1_0_1_7_1  1.8851765444399646
    blos_0_1_0_1_7  los_pick_0_1_0_1_0  1
    blos_0_1_0_1_8  los_0_1_0_1_8_1  1.443827364582713
    blos_0_1_0_1_8  los_dt_0_1_0_1_8_1  1.6692215562071455
    blos_0_1_0_1_8  los_pick_0_1_0_1_0  1
    blos_0_1_0_2_6  los_0_1_0_2_6_1  1.4310000000000005
    blos_0_1_0_2_6  los_dt_0_1_0_2_6_1  1.5960000000000005
    blos_0_1_0_2_6  los_pick_0_1_0_2_0  1
    blos_0_1_0_2_7  los_0_1_0_2_7_1  1.6597823528155322
    blos_0_1_0_2_7  los_dt_0_1_0_2_7_1  1.8851765444399646
    blos_0_1_0_2_7  los_pick_0_1_0_2_0  1
    blos_0_1_0_2_8  los_0_1_0_2_8_1  1.443827364582713
    blos_0_1_0_2_8  los_dt_0_1_0_2_8_1  1.6692215562071455
    blos_0_1_0_2_8  los_pick_0_1_0_2_0  1
    blos_0_1_0_3_6  los_0_1_0_3_6_1  1.4310000000000005
    blos_0_1_0_3_6  los_pick_0_1_0_3_0  1
    blos_0_1_0_3_7  los_0_1_0_3_7_1  1.6597823528155322
    blos_0_1_0_3_7  los_pick_0_1_0_3_0  1
    blos_0_1_0_3_8  los_0_1_0_3_8_1  1.443827364582713
    blos_0_1_0_3_8  los_pick_0_1_0_3_0  1
    blos_0_2_0_0_6  los_pick_0_2_0_0_0  1
    blos_0_2_0_0_7  los_pick_0_2_0_0_0  1
    blos_0_2_0_0_8  los_pick_0_2_0_0_0  1
    blos_0_2_0_1_6  los_0_2_0_1_6_1  1.4310000000000005
    blos_0_2_0_1_6  los_dt_0_2_0_1_6_1  1.5960000000000005
    blos_0_2_0_1_6  los_pick_0_2_0_1_0  1
    blos_0_2_0_1_7  los_0_2_0_1_7_1  1.6597823528155322
    blos_0_2_0_1_7  los_dt_0_2_0_1_7_1  1.8851765444399646
    blos_0_2_0_1_7  los_pick_0_2_0_1_0  1
    blos_0_2_0_1_8  los_0_2_0_1_8_1  1.443827364582713
    blos_0_2_0_1_8  los_dt_0_2_0_1_8_1  1.6692215562071455
    blos_0_2_0_1_8  los_pick_0_2_0_1_0  1
    blos_0_2_0_2_6  los_0_2_0_2_6_1  1.4310000000000005
    blos_0_2_0_2_6  los_dt_0_2_0_2_6_1  1.5960000000000005
    blos_0_2_0_2_6  los_pick_0_2_0_2_0  1
    blos_0_2_0_2_7  los_0_2_0_2_7_1  1.6597823528155322
    blos_0_2_0_2_7  los_dt_0_2_0_2_7_1  1.8851765444399646
    blos_0_2_0_2_7  los_pick_0_2_0_2_0  1
    blos_0_2_0_2_8  los_0_2_0_2_8_1  1.443827364582713
    blos_0_2_0_2_8  los_dt_0_2_0_2_8_1  1.6692215562071455
    blos_0_2_0_2_8  los_pick_0_2_0_2_0  1
    blos_0_2_0_3_6  los_0_2_0_3_6_1  1.4310000000000005
    blos_0_2_0_3_6  los_pick_0_2_0_3_0  1
    blos_0_2_0_3_7  los_0_2_0_3_7_1  1.6597823528155322
    blos_0_2_0_3_7  los_pick_0_2_0_3_0  1
    blos_0_2_0_3_8  los_0_2_0_3_8_1  1.443827364582713
    blos_0_2_0_3_8  los_pick_0_2_0_3_0  1
    blos_1_2_0_0_6  los_pick_1_2_0_0_0  1
    blos_1_2_0_0_7  los_pick_1_2_0_0_0  1
    blos_1_2_0_0_8  los_pick_1_2_0_0_0  1
    blos_1_2_0_0_9  los_pick_1_2_0_0_0  1
    blos_1_2_0_1_0  los_1_2_0_1_0_0  3.161
    blos_1_2_0_1_0  los_1_2_0_1_0_1  3.161
    blos_1_2_0_1_0  los_dt_1_2_0_1_0_0  3.326
    blos_1_2_0_1_0  los_dt_1_2_0_1_0_1  3.326
    blos_1_2_0_1_0  los_pick_1_2_0_1_0  1
    blos_1_2_0_1_1  los_1_2_0_1_1_0  4.403006301362611
    blos_1_2_0_1_1  los_1_2_0_1_1_1  4.403006301362611
    blos_1_2_0_1_1  los_dt_1_2_0_1_1_0  4.628400492987043
    blos_1_2_0_1_1  los_dt_1_2_0_1_1_1  4.628400492987043
    blos_1_2_0_1_1  los_pick_1_2_0_1_0  1
    blos_1_2_0_1_2  los_1_2_0_1_2_0  4.465230620005966
    blos_1_2_0_1_2  los_1_2_0_1_2_1  4.465230620005966
    blos_1_2_0_1_2  los_dt_1_2_0_1_2_0  4.690624811630398
    blos_1_2_0_1_2  los_dt_1_2_0_1_2_1  4.690624811630398
    blos_1_2_0_1_2  los_pick_1_2_0_1_0  1
    blos_1_2_0_1_4  los_1_2_0_1_4_0  3.6002306200059655
    blos_1_2_0_1_4  los_1_2_0_1_4_1  3.6002306200059655
    blos_1_2_0_1_4  los_dt_1_2_0_1_4_0  3.825624811630398
    blos_1_2_0_1_4  los_dt_1_2_0_1_4_1  3.825624811630398
    blos_1_2_0_1_4  los_pick_1_2_0_1_0  1
    blos_1_2_0_1_5  los_1_2_0_1_5_0  2.9047823528155323
    blos_1_2_0_1_5  los_1_2_0_1_5_1  2.9047823528155323
    blos_1_2_0_1_5  los_dt_1_2_0_1_5_0  3.130176544439964
    blos_1_2_0_1_5  los_dt_1_2_0_1_5_1  3.130176544439964
    blos_1_2_0_1_5  los_pick_1_2_0_1_0  1
    blos_1_2_0_1_6  los_1_2_0_1_6_0  1.4310000000000005
    blos_1_2_0_1_6  los_1_2_0_1_6_1  1.4310000000000005
    blos_1_2_0_1_6  los_dt_1_2_0_1_6_0  1.5960000000000005
    blos_1_2_0_1_6  los_dt_1_2_0_1_6_1  1.5960000000000005
    blos_1_2_0_1_6  los_pick_1_2_0_1_0  1
    blos_1_2_0_1_7  los_1_2_0_1_7_0  1.6597823528155322
    blos_1_2_0_1_7  los_1_2_0_1_7_1  1.6597823528155322
    blos_1_2_0_1_7  los_dt_1_2_0_1_7_0  1.8851765444399646
    blos_1_2_0_1_7  los_dt_1_2_0_1_7_1  1.8851765444399646
    blos_1_2_0_1_7  los_pick_1_2_0_1_0  1
    blos_1_2_0_1_8  los_1_2_0_1_8_0  1.443827364582713
    blos_1_2_0_1_8  los_1_2_0_1_8_1  1.443827364582713
    blos_1_2_0_1_8  los_dt_1_2_0_1_8_0  1.6692215562071455
    blos_1_2_0_1_8  los_dt_1_2_0_1_8_1  1.6692215562071455
    blos_1_2_0_1_8  los_pick_1_2_0_1_0  1
    blos_1_2_0_1_9  los_1_2_0_1_9_0  0.8409999999999997
    blos_1_2_0_1_9  los_1_2_0_1_9_1  0.8409999999999997
    blos_1_2_0_1_9  los_dt_1_2_0_1_9_0  1.0059999999999998
    blos_1_2_0_1_9  los_dt_1_2_0_1_9_1  1.0059999999999998
    blos_1_2_0_1_9  los_pick_1_2_0_1_0  1
    blos_1_2_0_1_10  los_1_2_0_1_10_0  2.3088273645827133
    blos_1_2_0_1_10  los_1_2_0_1_10_1  2.3088273645827133
    blos_1_2_0_1_10  los_dt_1_2_0_1_10_0  2.5342215562071457
    blos_1_2_0_1_10  los_dt_1_2_0_1_10_1  2.5342215562071457
    blos_1_2_0_1_10  los_pick_1_2_0_1_0  1
    blos_1_2_0_1_11  los_1_2_0_1_11_0  3.15800630136261
    blos_1_2_0_1_11  los_1_2_0_1_11_1  3.15800630136261
    blos_1_2_0_1_11  los_dt_1_2_0_1_11_0  3.3834004929870423
    blos_1_2_0_1_11  los_dt_1_2_0_1_11_1  3.3834004929870423
    blos_1_2_0_1_11  los_pick_1_2_0_1_0  1
    blos_1_2_0_2_0  los_1_2_0_2_0_0  3.161
    blos_1_2_0_2_0  los_1_2_0_2_0_1  3.161
    blos_1_2_0_2_0  los_dt_1_2_0_2_0_0  3.326
    blos_1_2_0_2_0  los_dt_1_2_0_2_0_1  3.326
    blos_1_2_0_2_0  los_pick_1_2_0_2_0  1
    blos_1_2_0_2_1  los_1_2_0_2_1_0  4.403006301362611
    blos_1_2_0_2_1  los_1_2_0_2_1_1  4.403006301362611
    blos_1_2_0_2_1  los_dt_1_2_0_2_1_0  4.628400492987043
    blos_1_2_0_2_1  los_dt_1_2_0_2_1_1  4.628400492987043
    blos_1_2_0_2_1  los_pick_1_2_0_2_0  1
    blos_1_2_0_2_2  los_1_2_0_2_2_0  4.465230620005966
    blos_1_2_0_2_2  los_1_2_0_2_2_1  4.465230620005966
    blos_1_2_0_2_2  los_dt_1_2_0_2_2_0  4.690624811630398
    blos_1_2_0_2_2  los_dt_1_2_0_2_2_1  4.690624811630398
    blos_1_2_0_2_2  los_pick_1_2_0_2_0  1
    blos_1_2_0_2_4  los_1_2_0_2_4_0  3.6002306200059655
    blos_1_2_0_2_4  los_1_2_0_2_4_1  3.6002306200059655
    blos_1_2_0_2_4  los_dt_1_2_0_2_4_0  3.825624811630398
    blos_1_2_0_2_4  los_dt_1_2_0_2_4_1  3.825624811630398
    blos_1_2_0_2_4  los_pick_1_2_0_2_0  1
    blos_1_2_0_2_5  los_1_2_0_2_5_0  2.9047823528155323
    blos_1_2_0_2_5  los_1_2_0_2_5_1  2.9047823528155323
    blos_1_2_0_2_5  los_dt_1_2_0_2_5_0  3.130176544439964
    blos_1_2_0_2_5  los_dt_1_2_0_2_5_1  3.130176544439964
    blos_1_2_0_2_5  los_pick_1_2_0_2_0  1
    blos_1_2_0_2_6  los_1_2_0_2_6_0  1.4310000000000005
    blos_1_2_0_2_6  los_1_2_0_2_6_1  1.4310000000000005
    blos_1_2_0_2_6  los_dt_1_2_0_2_6_0  1.5960000000000005
    blos_1_2_0_2_6  los_dt_1_2_0_2_6_1  1.5960000000000005
    blos_1_2_0_2_6  los_pick_1_2_0_2_0  1
    blos_1_2_0_2_7  los_1_2_0_2_7_0  1.6597823528155322
    blos_1_2_0_2_7  los_1_2_0_2_7_1  1.6597823528155322
    blos_1_2_0_2_7  los_dt_1_2_0_2_7_0  1.8851765444399646
    blos_1_2_0_2_7  los_dt_1_2_0_2_7_1  1.8851765444399646
    blos_1_2_0_2_7  los_pick_1_2_0_2_0  1
    blos_1_2_0_2_8  los_1_2_0_2_8_0  1.443827364582713
    blos_1_2_0_2_8  los_1_2_0_2_8_1  1.443827364582713
    blos_1_2_0_2_8  los_dt_1_2_0_2_8_0  1.6692215562071455
    blos_1_2_0_2_8  los_dt_1_2_0_2_8_1  1.6692215562071455
    blos_1_2_0_2_8  los_pick_1_2_0_2_0  1
    blos_1_2_0_2_9  los_1_2_0_2_9_0  0.8409999999999997
    blos_1_2_0_2_9  los_1_2_0_2_9_1  0.8409999999999997
    blos_1_2_0_2_9  los_dt_1_2_0_2_9_0  1.0059999999999998
    blos_1_2_0_2_9  los_dt_1_2_0_2_9_1  1.0059999999999998
    blos_1_2_0_2_9  los_pick_1_2_0_2_0  1
    blos_1_2_0_2_10  los_1_2_0_2_10_0  2.3088273645827133
    blos_1_2_0_2_10  los_1_2_0_2_10_1  2.3088273645827133
    blos_1_2_0_2_10  los_dt_1_2_0_2_10_0  2.5342215562071457
    blos_1_2_0_2_10  los_dt_1_2_0_2_10_1  2.5342215562071457
    blos_1_2_0_2_10  los_pick_1_2_0_2_0  1
    blos_1_2_0_2_11  los_1_2_0_2_11_0  3.15800630136261
    blos_1_2_0_2_11  los_1_2_0_2_11_1  3.15800630136261
    blos_1_2_0_2_11  los_dt_1_2_0_2_11_0  3.3834004929870423
    blos_1_2_0_2_11  los_dt_1_2_0_2_11_1  3.3834004929870423
    blos_1_2_0_2_11  los_pick_1_2_0_2_0  1
    blos_1_2_0_3_0  los_1_2_0_3_0_0  3.161
    blos_1_2_0_3_0  los_1_2_0_3_0_1  3.161
    blos_1_2_0_3_0  los_pick_1_2_0_3_0  1
    blos_1_2_0_3_1  los_1_2_0_3_1_0  4.403006301362611
    blos_1_2_0_3_1  los_1_2_0_3_1_1  4.403006301362611
    blos_1_2_0_3_1  los_pick_1_2_0_3_0  1
    blos_1_2_0_3_2  los_1_2_0_3_2_0  4.465230620005966
    blos_1_2_0_3_2  los_1_2_0_3_2_1  4.465230620005966
    blos_1_2_0_3_2  los_pick_1_2_0_3_0  1
    blos_1_2_0_3_4  los_1_2_0_3_4_0  3.6002306200059655
    blos_1_2_0_3_4  los_1_2_0_3_4_1  3.6002306200059655
    blos_1_2_0_3_4  los_pick_1_2_0_3_0  1
    blos_1_2_0_3_5  los_1_2_0_3_5_0  2.9047823528155323
    blos_1_2_0_3_5  los_1_2_0_3_5_1  2.9047823528155323
    blos_1_2_0_3_5  los_pick_1_2_0_3_0  1
    blos_1_2_0_3_6  los_1_2_0_3_6_0  1.4310000000000005
    blos_1_2_0_3_6  los_1_2_0_3_6_1  1.4310000000000005
    blos_1_2_0_3_6  los_pick_1_2_0_3_0  1
    blos_1_2_0_3_7  los_1_2_0_3_7_0  1.6597823528155322
    blos_1_2_0_3_7  los_1_2_0_3_7_1  1.6597823528155322
    blos_1_2_0_3_7  los_pick_1_2_0_3_0  1
    blos_1_2_0_3_8  los_1_2_0_3_8_0  1.443827364582713
    blos_1_2_0_3_8  los_1_2_0_3_8_1  1.443827364582713
    blos_1_2_0_3_8  los_pick_1_2_0_3_0  1
    blos_1_2_0_3_9  los_1_2_0_3_9_0  0.8409999999999997
    blos_1_2_0_3_9  los_1_2_0_3_9_1  0.8409999999999997
    blos_1_2_0_3_9  los_pick_1_2_0_3_0  1
    blos_1_2_0_3_10  los_1_2_0_3_10_0  2.3088273645827133
    blos_1_2_0_3_10  los_1_2_0_3_10_1  2.3088273645827133
    blos_1_2_0_3_10  los_pick_1_2_0_3_0  1
    blos_1_2_0_3_11  los_1_2_0_3_11_0  3.15800630136261
    blos_1_2_0_3_11  los_1_2_0_3_11_1  3.15800630136261
    blos_1_2_0_3_11  los_pick_1_2_0_3_0  1
    blos_0_1_1_0_0  los_pick_0_1_1_0_0  1
    blos_0_1_1_0_1  los_pick_0_1_1_0_0  1
    blos_0_1_1_0_2  los_pick_0_1_1_0_0  1
    blos_0_1_1_0_3  los_pick_0_1_1_0_0  1
    blos_0_1_1_0_11  los_pick_0_1_1_0_0  1
    blos_0_1_1_1_0  los_0_1_1_1_0_1  0.5509999999999999
    blos_0_1_1_1_0  los_dt_0_1_1_1_0_1  0.716
    blos_0_1_1_1_0  los_pick_0_1_1_1_0  1
    blos_0_1_1_1_1  los_0_1_1_1_1_1  1.0026799974852256
    blos_0_1_1_1_1  los_dt_0_1_1_1_1_1  1.2280741891096578
    blos_0_1_1_1_1  los_pick_0_1_1_1_0  1
    blos_0_1_1_1_2  los_0_1_1_1_2_1  1.185692699377445
    blos_0_1_1_1_2  los_dt_0_1_1_1_2_1  1.4110868910018775
    blos_0_1_1_1_2  los_pick_0_1_1_1_0  1
    blos_0_1_1_1_3  los_0_1_1_1_3_1  1.051
    blos_0_1_1_1_3  los_dt_0_1_1_1_3_1  1.216
    blos_0_1_1_1_3  los_pick_0_1_1_1_0  1
    blos_0_1_1_1_4  los_0_1_1_1_4_1  2.9756926993774444
    blos_0_1_1_1_4  los_dt_0_1_1_1_4_1  3.201086891001877
    blos_0_1_1_1_4  los_pick_0_1_1_1_0  1
    blos_0_1_1_1_11  los_0_1_1_1_11_1  1.7476799974852266
    blos_0_1_1_1_11  los_dt_0_1_1_1_11_1  1.973074189109659
    blos_0_1_1_1_11  los_pick_0_1_1_1_0  1
    blos_0_1_1_2_0  los_0_1_1_2_0_1  0.5509999999999999
    blos_0_1_1_2_0  los_dt_0_1_1_2_0_1  0.716
    blos_0_1_1_2_0  los_pick_0_1_1_2_0  1
    blos_0_1_1_2_1  los_0_1_1_2_1_1  1.0026799974852256
    blos_0_1_1_2_1  los_dt_0_1_1_2_1_1  1.2280741891096578
    blos_0_1_1_2_1  los_pick_0_1_1_2_0  1
    blos_0_1_1_2_2  los_0_1_1_2_2_1  1.185692699377445
    blos_0_1_1_2_2  los_dt_0_1_1_2_2_1  1.4110868910018775
    blos_0_1_1_2_2  los_pick_0_1_1_2_0  1
    blos_0_1_1_2_3  los_0_1_1_2_3_1  1.051
    blos_0_1_1_2_3  los_dt_0_1_1_2_3_1  1.216
    blos_0_1_1_2_3  los_pick_0_1_1_2_0  1
    blos_0_1_1_2_4  los_0_1_1_2_4_1  2.9756926993774444
    blos_0_1_1_2_4  los_dt_0_1_1_2_4_1  3.201086891001877
    blos_0_1_1_2_4  los_pick_0_1_1_2_0  1
    blos_0_1_1_2_11  los_0_1_1_2_11_1  1.7476799974852266
    blos_0_1_1_2_11  los_dt_0_1_1_2_11_1  1.973074189109659
    blos_0_1_1_2_11  los_pick_0_1_1_2_0  1
    blos_0_1_1_3_0  los_0_1_1_3_0_1  0.5509999999999999
    blos_0_1_1_3_0  los_pick_0_1_1_3_0  1
    blos_0_1_1_3_1  los_0_1_1_3_1_1  1.0026799974852256
    blos_0_1_1_3_1  los_pick_0_1_1_3_0  1
    blos_0_1_1_3_2  los_0_1_1_3_2_1  1.185692699377445
    blos_0_1_1_3_2  los_pick_0_1_1_3_0  1
    blos_0_1_1_3_3  los_0_1_1_3_3_1  1.051
    blos_0_1_1_3_3  los_pick_0_1_1_3_0  1
    blos_0_1_1_3_4  los_0_1_1_3_4_1  2.9756926993774444
    blos_0_1_1_3_4  los_pick_0_1_1_3_0  1
    blos_0_1_1_3_11  los_0_1_1_3_11_1  1.7476799974852266
    blos_0_1_1_3_11  los_pick_0_1_1_3_0  1
    blos_0_2_1_0_0  los_pick_0_2_1_0_0  1
    blos_0_2_1_0_1  los_pick_0_2_1_0_0  1
    blos_0_2_1_0_2  los_pick_0_2_1_0_0  1
    blos_0_2_1_0_3  los_pick_0_2_1_0_0  1
    blos_0_2_1_0_11  los_pick_0_2_1_0_0  1
    blos_0_2_1_1_0  los_0_2_1_1_0_1  0.5509999999999999
    blos_0_2_1_1_0  los_dt_0_2_1_1_0_1  0.716
    blos_0_2_1_1_0  los_pick_0_2_1_1_0  1
    blos_0_2_1_1_1  los_0_2_1_1_1_1  1.0026799974852256
    blos_0_2_1_1_1  los_dt_0_2_1_1_1_1  1.2280741891096578
    blos_0_2_1_1_1  los_pick_0_2_1_1_0  1
    blos_0_2_1_1_2  los_0_2_1_1_2_1  1.185692699377445
    blos_0_2_1_1_2  los_dt_0_2_1_1_2_1  1.4110868910018775
    blos_0_2_1_1_2  los_pick_0_2_1_1_0  1
    blos_0_2_1_1_3  los_0_2_1_1_3_1  1.051
    blos_0_2_1_1_3  los_dt_0_2_1_1_3_1  1.216
    blos_0_2_1_1_3  los_pick_0_2_1_1_0  1
    blos_0_2_1_1_4  los_0_2_1_1_4_1  2.9756926993774444
    blos_0_2_1_1_4  los_dt_0_2_1_1_4_1  3.201086891001877
    blos_0_2_1_1_4  los_pick_0_2_1_1_0  1
    blos_0_2_1_1_11  los_0_2_1_1_11_1  1.7476799974852266
    blos_0_2_1_1_11  los_dt_0_2_1_1_11_1  1.973074189109659
    blos_0_2_1_1_11  los_pick_0_2_1_1_0  1
    blos_0_2_1_2_0  los_0_2_1_2_0_1  0.5509999999999999
    blos_0_2_1_2_0  los_dt_0_2_1_2_0_1  0.716
    blos_0_2_1_2_0  los_pick_0_2_1_2_0  1
    blos_0_2_1_2_1  los_0_2_1_2_1_1  1.0026799974852256
    blos_0_2_1_2_1  los_dt_0_2_1_2_1_1  1.2280741891096578
    blos_0_2_1_2_1  los_pick_0_2_1_2_0  1
    blos_0_2_1_2_2  los_0_2_1_2_2_1  1.185692699377445
    blos_0_2_1_2_2  los_dt_0_2_1_2_2_1  1.4110868910018775
    blos_0_2_1_2_2  los_pick_0_2_1_2_0  1
    blos_0_2_1_2_3  los_0_2_1_2_3_1  1.051
    blos_0_2_1_2_3  los_dt_0_2_1_2_3_1  1.216
    blos_0_2_1_2_3  los_pick_0_2_1_2_0  1
    blos_0_2_1_2_4  los_0_2_1_2_4_1  2.9756926993774444
    blos_0_2_1_2_4  los_dt_0_2_1_2_4_1  3.201086891001877
    blos_0_2_1_2_4  los_pick_0_2_1_2_0  1
    blos_0_2_1_2_11  los_0_2_1_2_11_1  1.7476799974852266
    blos_0_2_1_2_11  los_dt_0_2_1_2_11_1  1.973074189109659
    blos_0_2_1_2_11  los_pick_0_2_1_2_0  1
    blos_0_2_1_3_0  los_0_2_1_3_0_1  0.5509999999999999
    blos_0_2_1_3_0  los_pick_0_2_1_3_0  1
    blos_0_2_1_3_1  los_0_2_1_3_1_1  1.0026799974852256
    blos_0_2_1_3_1  los_pick_0_2_1_3_0  1
    blos_0_2_1_3_2  los_0_2_1_3_2_1  1.185692699377445
    blos_0_2_1_3_2  los_pick_0_2_1_3_0  1
    blos_0_2_1_3_3  los_0_2_1_3_3_1  1.051
    blos_0_2_1_3_3  los_pick_0_2_1_3_0  1
    blos_0_2_1_3_4  los_0_2_1_3_4_1  2.9756926993774444
    blos_0_2_1_3_4  los_pick_0_2_1_3_0  1
    blos_0_2_1_3_11  los_0_2_1_3_11_1  1.7476799974852266
    blos_0_2_1_3_11  los_pick_0_2_1_3_0  1
    blos_1_2_1_0_0  los_pick_1_2_1_0_0  1
    blos_1_2_1_0_1  los_pick_1_2_1_0_0  1
    blos_1_2_1_0_2  los_pick_1_2_1_0_0  1
    blos_1_2_1_0_3  los_pick_1_2_1_0_0  1
    blos_1_2_1_0_11  los_pick_1_2_1_0_0  1
    blos_1_2_1_1_0  los_1_2_1_1_0_0  0.5509999999999999
    blos_1_2_1_1_0  los_1_2_1_1_0_1  0.5509999999999999
    blos_1_2_1_1_0  los_dt_1_2_1_1_0_0  0.716
    blos_1_2_1_1_0  los_dt_1_2_1_1_0_1  0.716
    blos_1_2_1_1_0  los_pick_1_2_1_1_0  1
    blos_1_2_1_1_1  los_1_2_1_1_1_0  1.0026799974852256
    blos_1_2_1_1_1  los_1_2_1_1_1_1  1.0026799974852256
    blos_1_2_1_1_1  los_dt_1_2_1_1_1_0  1.2280741891096578
    blos_1_2_1_1_1  los_dt_1_2_1_1_1_1  1.2280741891096578
    blos_1_2_1_1_1  los_pick_1_2_1_1_0  1
    blos_1_2_1_1_2  los_1_2_1_1_2_0  1.185692699377445
    blos_1_2_1_1_2  los_1_2_1_1_2_1  1.185692699377445
    blos_1_2_1_1_2  los_dt_1_2_1_1_2_0  1.4110868910018775
    blos_1_2_1_1_2  los_dt_1_2_1_1_2_1  1.4110868910018775
    blos_1_2_1_1_2  los_pick_1_2_1_1_0  1
    blos_1_2_1_1_3  los_1_2_1_1_3_0  1.051
    blos_1_2_1_1_3  los_1_2_1_1_3_1  1.051
    blos_1_2_1_1_3  los_dt_1_2_1_1_3_0  1.216
    blos_1_2_1_1_3  los_dt_1_2_1_1_3_1  1.216
    blos_1_2_1_1_3  los_pick_1_2_1_1_0  1
    blos_1_2_1_1_4  los_1_2_1_1_4_0  2.9756926993774444
    blos_1_2_1_1_4  los_1_2_1_1_4_1  2.9756926993774444
    blos_1_2_1_1_4  los_dt_1_2_1_1_4_0  3.201086891001877
    blos_1_2_1_1_4  los_dt_1_2_1_1_4_1  3.201086891001877
    blos_1_2_1_1_4  los_pick_1_2_1_1_0  1
    blos_1_2_1_1_5  los_1_2_1_1_5_0  4.103050943033517
    blos_1_2_1_1_5  los_1_2_1_1_5_1  4.103050943033517
    blos_1_2_1_1_5  los_dt_1_2_1_1_5_0  4.328445134657948
    blos_1_2_1_1_5  los_dt_1_2_1_1_5_1  4.328445134657948
    blos_1_2_1_1_5  los_pick_1_2_1_1_0  1
    blos_1_2_1_1_6  los_1_2_1_1_6_0  4.131
    blos_1_2_1_1_6  los_1_2_1_1_6_1  4.131
    blos_1_2_1_1_6  los_dt_1_2_1_1_6_0  4.296
    blos_1_2_1_1_6  los_dt_1_2_1_1_6_1  4.296
    blos_1_2_1_1_6  los_pick_1_2_1_1_0  1
    blos_1_2_1_1_7  los_1_2_1_1_7_0  4.848050943033516
    blos_1_2_1_1_7  los_1_2_1_1_7_1  4.848050943033516
    blos_1_2_1_1_7  los_dt_1_2_1_1_7_0  5.073445134657948
    blos_1_2_1_1_7  los_dt_1_2_1_1_7_1  5.073445134657948
    blos_1_2_1_1_7  los_pick_1_2_1_1_0  1
    blos_1_2_1_1_8  los_1_2_1_1_8_0  4.26607055101626
    blos_1_2_1_1_8  los_1_2_1_1_8_1  4.26607055101626
    blos_1_2_1_1_8  los_dt_1_2_1_1_8_0  4.491464742640693
    blos_1_2_1_1_8  los_dt_1_2_1_1_8_1  4.491464742640693
    blos_1_2_1_1_8  los_pick_1_2_1_1_0  1
    blos_1_2_1_1_9  los_1_2_1_1_9_0  2.541
    blos_1_2_1_1_9  los_1_2_1_1_9_1  2.541
    blos_1_2_1_1_9  los_dt_1_2_1_1_9_0  2.706
    blos_1_2_1_1_9  los_dt_1_2_1_1_9_1  2.706
    blos_1_2_1_1_9  los_pick_1_2_1_1_0  1
    blos_1_2_1_1_10  los_1_2_1_1_10_0  2.476070551016259
    blos_1_2_1_1_10  los_1_2_1_1_10_1  2.476070551016259
    blos_1_2_1_1_10  los_dt_1_2_1_1_10_0  2.7014647426406913
    blos_1_2_1_1_10  los_dt_1_2_1_1_10_1  2.7014647426406913
    blos_1_2_1_1_10  los_pick_1_2_1_1_0  1
    blos_1_2_1_1_11  los_1_2_1_1_11_0  1.7476799974852266
    blos_1_2_1_1_11  los_1_2_1_1_11_1  1.7476799974852266
    blos_1_2_1_1_11  los_dt_1_2_1_1_11_0  1.973074189109659
    blos_1_2_1_1_11  los_dt_1_2_1_1_11_1  1.973074189109659
    blos_1_2_1_1_11  los_pick_1_2_1_1_0  1
    blos_1_2_1_2_0  los_1_2_1_2_0_0  0.5509999999999999
    blos_1_2_1_2_0  los_1_2_1_2_0_1  0.5509999999999999
    blos_1_2_1_2_0  los_dt_1_2_1_2_0_0  0.716
    blos_1_2_1_2_0  los_dt_1_2_1_2_0_1  0.716
    blos_1_2_1_2_0  los_pick_1_2_1_2_0  1
    blos_1_2_1_2_1  los_1_2_1_2_1_0  1.0026799974852256
    blos_1_2_1_2_1  los_1_2_1_2_1_1  1.0026799974852256
    blos_1_2_1_2_1  los_dt_1_2_1_2_1_0  1.2280741891096578
    blos_1_2_1_2_1  los_dt_1_2_1_2_1_1  1.2280741891096578
    blos_1_2_1_2_1  los_pick_1_2_1_2_0  1
    blos_1_2_1_2_2  los_1_2_1_2_2_0  1.185692699377445
    blos_1_2_1_2_2  los_1_2_1_2_2_1  1.185692699377445
    blos_1_2_1_2_2  los_dt_1_2_1_2_2_0  1.4110868910018775
    blos_1_2_1_2_2  los_dt_1_2_1_2_2_1  1.4110868910018775
    blos_1_2_1_2_2  los_pick_1_2_1_2_0  1
    blos_1_2_1_2_3  los_1_2_1_2_3_0  1.051
    blos_1_2_1_2_3  los_1_2_1_2_3_1  1.051
    blos_1_2_1_2_3  los_dt_1_2_1_2_3_0  1.216
    blos_1_2_1_2_3  los_dt_1_2_1_2_3_1  1.216
    blos_1_2_1_2_3  los_pick_1_2_1_2_0  1
    blos_1_2_1_2_4  los_1_2_1_2_4_0  2.9756926993774444
    blos_1_2_1_2_4  los_1_2_1_2_4_1  2.9756926993774444
    blos_1_2_1_2_4  los_dt_1_2_1_2_4_0  3.201086891001877
    blos_1_2_1_2_4  los_dt_1_2_1_2_4_1  3.201086891001877
    blos_1_2_1_2_4  los_pick_1_2_1_2_0  1
    blos_1_2_1_2_5  los_1_2_1_2_5_0  4.103050943033517
    blos_1_2_1_2_5  los_1_2_1_2_5_1  4.103050943033517
    blos_1_2_1_2_5  los_dt_1_2_1_2_5_0  4.328445134657948
    blos_1_2_1_2_5  los_dt_1_2_1_2_5_1  4.328445134657948
    blos_1_2_1_2_5  los_pick_1_2_1_2_0  1
    blos_1_2_1_2_6  los_1_2_1_2_6_0  4.131
    blos_1_2_1_2_6  los_1_2_1_2_6_1  4.131
    blos_1_2_1_2_6  los_dt_1_2_1_2_6_0  4.296
    blos_1_2_1_2_6  los_dt_1_2_1_2_6_1  4.296
    blos_1_2_1_2_6  los_pick_1_2_1_2_0  1
    blos_1_2_1_2_7  los_1_2_1_2_7_0  4.848050943033516
    blos_1_2_1_2_7  los_1_2_1_2_7_1  4.848050943033516
    blos_1_2_1_2_7  los_dt_1_2_1_2_7_0  5.073445134657948
    blos_1_2_1_2_7  los_dt_1_2_1_2_7_1  5.073445134657948
    blos_1_2_1_2_7  los_pick_1_2_1_2_0  1
    blos_1_2_1_2_8  los_1_2_1_2_8_0  4.26607055101626
    blos_1_2_1_2_8  los_1_2_1_2_8_1  4.26607055101626
    blos_1_2_1_2_8  los_dt_1_2_1_2_8_0  4.491464742640693
    blos_1_2_1_2_8  los_dt_1_2_1_2_8_1  4.491464742640693
    blos_1_2_1_2_8  los_pick_1_2_1_2_0  1
    blos_1_2_1_2_9  los_1_2_1_2_9_0  2.541
    blos_1_2_1_2_9  los_1_2_1_2_9_1  2.541
    blos_1_2_1_2_9  los_dt_1_2_1_2_9_0  2.706
    blos_1_2_1_2_9  los_dt_1_2_1_2_9_1  2.706
    blos_1_2_1_2_9  los_pick_1_2_1_2_0  1
    blos_1_2_1_2_10  los_1_2_1_2_10_0  2.476070551016259
    blos_1_2_1_2_10  los_1_2_1_2_10_1  2.476070551016259
    blos_1_2_1_2_10  los_dt_1_2_1_2_10_0  2.7014647426406913
    blos_1_2_1_2_10  los_dt_1_2_1_2_10_1  2.7014647426406913
    blos_1_2_1_2_10  los_pick_1_2_1_2_0  1
    blos_1_2_1_2_11  los_1_2_1_2_11_0  1.7476799974852266
    blos_1_2_1_2_11  los_1_2_1_2_11_1  1.7476799974852266
    blos_1_2_1_2_11  los_dt_1_2_1_2_11_0  1.973074189109659
    blos_1_2_1_2_11  los_dt_1_2_1_2_11_1  1.973074189109659
    blos_1_2_1_2_11  los_pick_1_2_1_2_0  1
    blos_1_2_1_3_0  los_1_2_1_3_0_0  0.5509999999999999
    blos_1_2_1_3_0  los_1_2_1_3_0_1  0.5509999999999999
    blos_1_2_1_3_0  los_pick_1_2_1_3_0  1
    blos_1_2_1_3_1  los_1_2_1_3_1_0  1.0026799974852256
    blos_1_2_1_3_1  los_1_2_1_3_1_1  1.0026799974852256
    blos_1_2_1_3_1  los_pick_1_2_1_3_0  1
    blos_1_2_1_3_2  los_1_2_1_3_2_0  1.185692699377445
    blos_1_2_1_3_2  los_1_2_1_3_2_1  1.185692699377445
    blos_1_2_1_3_2  los_pick_1_2_1_3_0  1
    blos_1_2_1_3_3  los_1_2_1_3_3_0  1.051
    blos_1_2_1_3_3  los_1_2_1_3_3_1  1.051
    blos_1_2_1_3_3  los_pick_1_2_1_3_0  1
    blos_1_2_1_3_4  los_1_2_1_3_4_0  2.9756926993774444
    blos_1_2_1_3_4  los_1_2_1_3_4_1  2.9756926993774444
    blos_1_2_1_3_4  los_pick_1_2_1_3_0  1
    blos_1_2_1_3_5  los_1_2_1_3_5_0  4.103050943033517
    blos_1_2_1_3_5  los_1_2_1_3_5_1  4.103050943033517
    blos_1_2_1_3_5  los_pick_1_2_1_3_0  1
    blos_1_2_1_3_6  los_1_2_1_3_6_0  4.131
    blos_1_2_1_3_6  los_1_2_1_3_6_1  4.131
    blos_1_2_1_3_6  los_pick_1_2_1_3_0  1
    blos_1_2_1_3_7  los_1_2_1_3_7_0  4.848050943033516
    blos_1_2_1_3_7  los_1_2_1_3_7_1  4.848050943033516
    blos_1_2_1_3_7  los_pick_1_2_1_3_0  1
    blos_1_2_1_3_8  los_1_2_1_3_8_0  4.26607055101626
    blos_1_2_1_3_8  los_1_2_1_3_8_1  4.26607055101626
    blos_1_2_1_3_8  los_pick_1_2_1_3_0  1
    blos_1_2_1_3_9  los_1_2_1_3_9_0  2.541
    blos_1_2_1_3_9  los_1_2_1_3_9_1  2.541
    blos_1_2_1_3_9  los_pick_1_2_1_3_0  1
    blos_1_2_1_3_10  los_1_2_1_3_10_0  2.476070551016259
    blos_1_2_1_3_10  los_1_2_1_3_10_1  2.476070551016259
    blos_1_2_1_3_10  los_pick_1_2_1_3_0  1
    blos_1_2_1_3_11  los_1_2_1_3_11_0  1.7476799974852266
    blos_1_2_1_3_11  los_1_2_1_3_11_1  1.7476799974852266
    blos_1_2_1_3_11  los_pick_1_2_1_3_0  1
    blos_0_1_2_0_0  los_pick_0_1_2_0_0  1
    blos_0_1_2_0_1  los_pick_0_1_2_0_0  1
    blos_0_1_2_0_9  los_pick_0_1_2_0_0  1
    blos_0_1_2_0_10  los_pick_0_1_2_0_0  1
    blos_0_1_2_0_11  los_pick_0_1_2_0_0  1
    blos_0_1_2_0_13  los_pick_0_1_2_0_0  1
    blos_0_1_2_1_0  los_0_1_2_1_0_1  0.7010000000000001
    blos_0_1_2_1_0  los_dt_0_1_2_1_0_1  0.866
    blos_0_1_2_1_0  los_pick_0_1_2_1_0  1
    blos_0_1_2_1_1  los_0_1_2_1_1_1  2.1825838080528914
    blos_0_1_2_1_1  los_dt_0_1_2_1_1_1  2.407977999677324
    blos_0_1_2_1_1  los_pick_0_1_2_1_0  1
    blos_0_1_2_1_2  los_0_1_2_1_2_1  3.079346047324766
    blos_0_1_2_1_2  los_dt_0_1_2_1_2_1  3.3047402389491984
    blos_0_1_2_1_2  los_pick_0_1_2_1_0  1
    blos_0_1_2_1_9  los_0_1_2_1_9_1  0.5310000000000001
    blos_0_1_2_1_9  los_dt_0_1_2_1_9_1  0.6960000000000002
    blos_0_1_2_1_9  los_pick_0_1_2_1_0  1
    blos_0_1_2_1_10  los_0_1_2_1_10_1  0.7553594894095377
    blos_0_1_2_1_10  los_dt_0_1_2_1_10_1  0.9807536810339701
    blos_0_1_2_1_10  los_pick_0_1_2_1_0  1
    blos_0_1_2_1_11  los_0_1_2_1_11_1  0.7773210136366033
    blos_0_1_2_1_11  los_dt_0_1_2_1_11_1  1.0027152052610357
    blos_0_1_2_1_11  los_pick_0_1_2_1_0  1
    blos_0_1_2_1_13  los_0_1_2_1_13_1  0.6880996863878661
    blos_0_1_2_1_13  los_dt_0_1_2_1_13_1  0.8836755549248159
    blos_0_1_2_1_13  los_pick_0_1_2_1_0  1
    blos_0_1_2_2_0  los_0_1_2_2_0_1  0.7010000000000001
    blos_0_1_2_2_0  los_dt_0_1_2_2_0_1  0.866
    blos_0_1_2_2_0  los_pick_0_1_2_2_0  1
    blos_0_1_2_2_1  los_0_1_2_2_1_1  2.1825838080528914
    blos_0_1_2_2_1  los_dt_0_1_2_2_1_1  2.407977999677324
    blos_0_1_2_2_1  los_pick_0_1_2_2_0  1
    blos_0_1_2_2_2  los_0_1_2_2_2_1  3.079346047324766
    blos_0_1_2_2_2  los_dt_0_1_2_2_2_1  3.3047402389491984
    blos_0_1_2_2_2  los_pick_0_1_2_2_0  1
    blos_0_1_2_2_9  los_0_1_2_2_9_1  0.5310000000000001
    blos_0_1_2_2_9  los_dt_0_1_2_2_9_1  0.6960000000000002
    blos_0_1_2_2_9  los_pick_0_1_2_2_0  1
    blos_0_1_2_2_10  los_0_1_2_2_10_1  0.7553594894095377
    blos_0_1_2_2_10  los_dt_0_1_2_2_10_1  0.9807536810339701
    blos_0_1_2_2_10  los_pick_0_1_2_2_0  1
    blos_0_1_2_2_11  los_0_1_2_2_11_1  0.7773210136366033
    blos_0_1_2_2_11  los_dt_0_1_2_2_11_1  1.0027152052610357
    blos_0_1_2_2_11  los_pick_0_1_2_2_0  1
    blos_0_1_2_2_13  los_0_1_2_2_13_1  0.6880996863878661
    blos_0_1_2_2_13  los_dt_0_1_2_2_13_1  0.8836755549248159
    blos_0_1_2_2_13  los_pick_0_1_2_2_0  1
    blos_0_1_2_3_0  los_0_1_2_3_0_1  0.7010000000000001
    blos_0_1_2_3_0  los_pick_0_1_2_3_0  1
    blos_0_1_2_3_1  los_0_1_2_3_1_1  2.1825838080528914
    blos_0_1_2_3_1  los_pick_0_1_2_3_0  1
    blos_0_1_2_3_2  los_0_1_2_3_2_1  3.079346047324766
    blos_0_1_2_3_2  los_pick_0_1_2_3_0  1
    blos_0_1_2_3_9  los_0_1_2_3_9_1  0.5310000000000001
    blos_0_1_2_3_9  los_pick_0_1_2_3_0  1
    blos_0_1_2_3_10  los_0_1_2_3_10_1  0.7553594894095377
    blos_0_1_2_3_10  los_pick_0_1_2_3_0  1
    blos_0_1_2_3_11  los_0_1_2_3_11_1  0.7773210136366033
    blos_0_1_2_3_11  los_pick_0_1_2_3_0  1
    blos_0_1_2_3_13  los_0_1_2_3_13_1  0.6880996863878661
    blos_0_1_2_3_13  los_pick_0_1_2_3_0  1
    blos_0_2_2_0_0  los_pick_0_2_2_0_0  1
    blos_0_2_2_0_9  los_pick_0_2_2_0_0  1
    blos_0_2_2_0_10  los_pick_0_2_2_0_0  1
    blos_0_2_2_0_11  los_pick_0_2_2_0_0  1
    blos_0_2_2_0_13  los_pick_0_2_2_0_0  1
    blos_0_2_2_1_0  los_0_2_2_1_0_1  0.7010000000000001
    blos_0_2_2_1_0  los_dt_0_2_2_1_0_1  0.866
    blos_0_2_2_1_0  los_pick_0_2_2_1_0  1
    blos_0_2_2_1_1  los_0_2_2_1_1_1  2.1825838080528914
    blos_0_2_2_1_1  los_dt_0_2_2_1_1_1  2.407977999677324
    blos_0_2_2_1_1  los_pick_0_2_2_1_0  1
    blos_0_2_2_1_2  los_0_2_2_1_2_1  3.079346047324766
    blos_0_2_2_1_2  los_dt_0_2_2_1_2_1  3.3047402389491984
    blos_0_2_2_1_2  los_pick_0_2_2_1_0  1
    blos_0_2_2_1_9  los_0_2_2_1_9_1  0.5310000000000001
    blos_0_2_2_1_9  los_dt_0_2_2_1_9_1  0.6960000000000002
    blos_0_2_2_1_9  los_pick_0_2_2_1_0  1
    blos_0_2_2_1_10  los_0_2_2_1_10_1  0.7553594894095377
    blos_0_2_2_1_10  los_dt_0_2_2_1_10_1  0.9807536810339701
    blos_0_2_2_1_10  los_pick_0_2_2_1_0  1
    blos_0_2_2_1_11  los_0_2_2_1_11_1  0.7773210136366033
    blos_0_2_2_1_11  los_dt_0_2_2_1_11_1  1.0027152052610357
    blos_0_2_2_1_11  los_pick_0_2_2_1_0  1
    blos_0_2_2_1_13  los_0_2_2_1_13_1  0.6880996863878661
    blos_0_2_2_1_13  los_dt_0_2_2_1_13_1  0.8836755549248159
    blos_0_2_2_1_13  los_pick_0_2_2_1_0  1
    blos_0_2_2_2_0  los_0_2_2_2_0_1  0.7010000000000001
    blos_0_2_2_2_0  los_dt_0_2_2_2_0_1  0.866
    blos_0_2_2_2_0  los_pick_0_2_2_2_0  1
    blos_0_2_2_2_1  los_0_2_2_2_1_1  2.1825838080528914
    blos_0_2_2_2_1  los_dt_0_2_2_2_1_1  2.407977999677324
    blos_0_2_2_2_1  los_pick_0_2_2_2_0  1
    blos_0_2_2_2_2  los_0_2_2_2_2_1  3.079346047324766
    blos_0_2_2_2_2  los_dt_0_2_2_2_2_1  3.3047402389491984
    blos_0_2_2_2_2  los_pick_0_2_2_2_0  1
    blos_0_2_2_2_9  los_0_2_2_2_9_1  0.5310000000000001
    blos_0_2_2_2_9  los_dt_0_2_2_2_9_1  0.6960000000000002
    blos_0_2_2_2_9  los_pick_0_2_2_2_0  1
    blos_0_2_2_2_10  los_0_2_2_2_10_1  0.7553594894095377
    blos_0_2_2_2_10  los_dt_0_2_2_2_10_1  0.9807536810339701
    blos_0_2_2_2_10  los_pick_0_2_2_2_0  1
    blos_0_2_2_2_11  los_0_2_2_2_11_1  0.7773210136366033
    blos_0_2_2_2_11  los_dt_0_2_2_2_11_1  1.0027152052610357
    blos_0_2_2_2_11  los_pick_0_2_2_2_0  1
    blos_0_2_2_2_13  los_0_2_2_2_13_1  0.6880996863878661
    blos_0_2_2_2_13  los_dt_0_2_2_2_13_1  0.8836755549248159
    blos_0_2_2_2_13  los_pick_0_2_2_2_0  1
    blos_0_2_2_3_0  los_0_2_2_3_0_1  0.7010000000000001
    blos_0_2_2_3_0  los_pick_0_2_2_3_0  1
    blos_0_2_2_3_1  los_0_2_2_3_1_1  2.1825838080528914
    blos_0_2_2_3_1  los_pick_0_2_2_3_0  1
    blos_0_2_2_3_2  los_0_2_2_3_2_1  3.079346047324766
    blos_0_2_2_3_2  los_pick_0_2_2_3_0  1
    blos_0_2_2_3_9  los_0_2_2_3_9_1  0.5310000000000001
    blos_0_2_2_3_9  los_pick_0_2_2_3_0  1
    blos_0_2_2_3_10  los_0_2_2_3_10_1  0.7553594894095377
    blos_0_2_2_3_10  los_pick_0_2_2_3_0  1
    blos_0_2_2_3_11  los_0_2_2_3_11_1  0.7773210136366033
    blos_0_2_2_3_11  los_pick_0_2_2_3_0  1
    blos_0_2_2_3_13  los_0_2_2_3_13_1  0.6880996863878661
    blos_0_2_2_3_13  los_pick_0_2_2_3_0  1
    blos_1_2_2_0_0  los_pick_1_2_2_0_0  1
    blos_1_2_2_0_9  los_pick_1_2_2_0_0  1
    blos_1_2_2_0_10  los_pick_1_2_2_0_0  1
    blos_1_2_2_0_11  los_pick_1_2_2_0_0  1
    blos_1_2_2_0_12  los_pick_1_2_2_0_0  1
    blos_1_2_2_0_13  los_pick_1_2_2_0_0  1
    blos_1_2_2_1_0  los_1_2_2_1_0_0  0.7010000000000001
    blos_1_2_2_1_0  los_1_2_2_1_0_1  0.7010000000000001
    blos_1_2_2_1_0  los_dt_1_2_2_1_0_0  0.866
    blos_1_2_2_1_0  los_dt_1_2_2_1_0_1  0.866
    blos_1_2_2_1_0  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_1  los_1_2_2_1_1_0  2.1825838080528914
    blos_1_2_2_1_1  los_1_2_2_1_1_1  2.1825838080528914
    blos_1_2_2_1_1  los_dt_1_2_2_1_1_0  2.407977999677324
    blos_1_2_2_1_1  los_dt_1_2_2_1_1_1  2.407977999677324
    blos_1_2_2_1_1  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_2  los_1_2_2_1_2_0  3.079346047324766
    blos_1_2_2_1_2  los_1_2_2_1_2_1  3.079346047324766
    blos_1_2_2_1_2  los_dt_1_2_2_1_2_0  3.3047402389491984
    blos_1_2_2_1_2  los_dt_1_2_2_1_2_1  3.3047402389491984
    blos_1_2_2_1_2  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_5  los_1_2_2_1_5_0  5.2873329753362714
    blos_1_2_2_1_5  los_1_2_2_1_5_1  5.2873329753362714
    blos_1_2_2_1_5  los_dt_1_2_2_1_5_0  5.512727166960703
    blos_1_2_2_1_5  los_dt_1_2_2_1_5_1  5.512727166960703
    blos_1_2_2_1_5  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_6  los_1_2_2_1_6_0  4.331
    blos_1_2_2_1_6  los_1_2_2_1_6_1  4.331
    blos_1_2_2_1_6  los_dt_1_2_2_1_6_0  4.496
    blos_1_2_2_1_6  los_dt_1_2_2_1_6_1  4.496
    blos_1_2_2_1_6  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_7  los_1_2_2_1_7_0  3.9762560237904045
    blos_1_2_2_1_7  los_1_2_2_1_7_1  3.9762560237904045
    blos_1_2_2_1_7  los_dt_1_2_2_1_7_0  4.201650215414837
    blos_1_2_2_1_7  los_dt_1_2_2_1_7_1  4.201650215414837
    blos_1_2_2_1_7  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_8  los_1_2_2_1_8_0  2.556077457106784
    blos_1_2_2_1_8  los_1_2_2_1_8_1  2.556077457106784
    blos_1_2_2_1_8  los_dt_1_2_2_1_8_0  2.7814716487312166
    blos_1_2_2_1_8  los_dt_1_2_2_1_8_1  2.7814716487312166
    blos_1_2_2_1_8  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_9  los_1_2_2_1_9_0  0.5310000000000001
    blos_1_2_2_1_9  los_1_2_2_1_9_1  0.5310000000000001
    blos_1_2_2_1_9  los_dt_1_2_2_1_9_0  0.6960000000000002
    blos_1_2_2_1_9  los_dt_1_2_2_1_9_1  0.6960000000000002
    blos_1_2_2_1_9  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_10  los_1_2_2_1_10_0  0.7553594894095377
    blos_1_2_2_1_10  los_1_2_2_1_10_1  0.7553594894095377
    blos_1_2_2_1_10  los_dt_1_2_2_1_10_0  0.9807536810339701
    blos_1_2_2_1_10  los_dt_1_2_2_1_10_1  0.9807536810339701
    blos_1_2_2_1_10  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_11  los_1_2_2_1_11_0  0.7773210136366033
    blos_1_2_2_1_11  los_1_2_2_1_11_1  0.7773210136366033
    blos_1_2_2_1_11  los_dt_1_2_2_1_11_0  1.0027152052610357
    blos_1_2_2_1_11  los_dt_1_2_2_1_11_1  1.0027152052610357
    blos_1_2_2_1_11  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_12  los_1_2_2_1_12_0  1.1167171132697034
    blos_1_2_2_1_12  los_1_2_2_1_12_1  1.1167171132697034
    blos_1_2_2_1_12  los_dt_1_2_2_1_12_0  1.3052935169832205
    blos_1_2_2_1_12  los_dt_1_2_2_1_12_1  1.3052935169832205
    blos_1_2_2_1_12  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_13  los_1_2_2_1_13_0  0.6880996863878661
    blos_1_2_2_1_13  los_1_2_2_1_13_1  0.6880996863878661
    blos_1_2_2_1_13  los_dt_1_2_2_1_13_0  0.8836755549248159
    blos_1_2_2_1_13  los_dt_1_2_2_1_13_1  0.8836755549248159
    blos_1_2_2_1_13  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_14  los_1_2_2_1_14_0  3.2260040489770754
    blos_1_2_2_1_14  los_1_2_2_1_14_1  3.2260040489770754
    blos_1_2_2_1_14  los_dt_1_2_2_1_14_0  3.427214348138357
    blos_1_2_2_1_14  los_dt_1_2_2_1_14_1  3.427214348138357
    blos_1_2_2_1_14  los_pick_1_2_2_1_0  1
    blos_1_2_2_1_15  los_1_2_2_1_15_0  4.7965935329037315
    blos_1_2_2_1_15  los_1_2_2_1_15_1  4.7965935329037315
    blos_1_2_2_1_15  los_dt_1_2_2_1_15_0  4.992045976799768
    blos_1_2_2_1_15  los_dt_1_2_2_1_15_1  4.992045976799768
    blos_1_2_2_1_15  los_pick_1_2_2_1_0  1
    blos_1_2_2_2_0  los_1_2_2_2_0_0  0.7010000000000001
    blos_1_2_2_2_0  los_1_2_2_2_0_1  0.7010000000000001
    blos_1_2_2_2_0  los_dt_1_2_2_2_0_0  0.866
    blos_1_2_2_2_0  los_dt_1_2_2_2_0_1  0.866
    blos_1_2_2_2_0  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_1  los_1_2_2_2_1_0  2.1825838080528914
    blos_1_2_2_2_1  los_1_2_2_2_1_1  2.1825838080528914
    blos_1_2_2_2_1  los_dt_1_2_2_2_1_0  2.407977999677324
    blos_1_2_2_2_1  los_dt_1_2_2_2_1_1  2.407977999677324
    blos_1_2_2_2_1  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_2  los_1_2_2_2_2_0  3.079346047324766
    blos_1_2_2_2_2  los_1_2_2_2_2_1  3.079346047324766
    blos_1_2_2_2_2  los_dt_1_2_2_2_2_0  3.3047402389491984
    blos_1_2_2_2_2  los_dt_1_2_2_2_2_1  3.3047402389491984
    blos_1_2_2_2_2  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_5  los_1_2_2_2_5_0  5.2873329753362714
    blos_1_2_2_2_5  los_1_2_2_2_5_1  5.2873329753362714
    blos_1_2_2_2_5  los_dt_1_2_2_2_5_0  5.512727166960703
    blos_1_2_2_2_5  los_dt_1_2_2_2_5_1  5.512727166960703
    blos_1_2_2_2_5  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_6  los_1_2_2_2_6_0  4.331
    blos_1_2_2_2_6  los_1_2_2_2_6_1  4.331
    blos_1_2_2_2_6  los_dt_1_2_2_2_6_0  4.496
    blos_1_2_2_2_6  los_dt_1_2_2_2_6_1  4.496
    blos_1_2_2_2_6  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_7  los_1_2_2_2_7_0  3.9762560237904045
    blos_1_2_2_2_7  los_1_2_2_2_7_1  3.9762560237904045
    blos_1_2_2_2_7  los_dt_1_2_2_2_7_0  4.201650215414837
    blos_1_2_2_2_7  los_dt_1_2_2_2_7_1  4.201650215414837
    blos_1_2_2_2_7  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_8  los_1_2_2_2_8_0  2.556077457106784
    blos_1_2_2_2_8  los_1_2_2_2_8_1  2.556077457106784
    blos_1_2_2_2_8  los_dt_1_2_2_2_8_0  2.7814716487312166
    blos_1_2_2_2_8  los_dt_1_2_2_2_8_1  2.7814716487312166
    blos_1_2_2_2_8  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_9  los_1_2_2_2_9_0  0.5310000000000001
    blos_1_2_2_2_9  los_1_2_2_2_9_1  0.5310000000000001
    blos_1_2_2_2_9  los_dt_1_2_2_2_9_0  0.6960000000000002
    blos_1_2_2_2_9  los_dt_1_2_2_2_9_1  0.6960000000000002
    blos_1_2_2_2_9  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_10  los_1_2_2_2_10_0  0.7553594894095377
    blos_1_2_2_2_10  los_1_2_2_2_10_1  0.7553594894095377
    blos_1_2_2_2_10  los_dt_1_2_2_2_10_0  0.9807536810339701
    blos_1_2_2_2_10  los_dt_1_2_2_2_10_1  0.9807536810339701
    blos_1_2_2_2_10  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_11  los_1_2_2_2_11_0  0.7773210136366033
    blos_1_2_2_2_11  los_1_2_2_2_11_1  0.7773210136366033
    blos_1_2_2_2_11  los_dt_1_2_2_2_11_0  1.0027152052610357
    blos_1_2_2_2_11  los_dt_1_2_2_2_11_1  1.0027152052610357
    blos_1_2_2_2_11  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_12  los_1_2_2_2_12_0  1.1167171132697034
    blos_1_2_2_2_12  los_1_2_2_2_12_1  1.1167171132697034
    blos_1_2_2_2_12  los_dt_1_2_2_2_12_0  1.3052935169832205
    blos_1_2_2_2_12  los_dt_1_2_2_2_12_1  1.3052935169832205
    blos_1_2_2_2_12  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_13  los_1_2_2_2_13_0  0.6880996863878661
    blos_1_2_2_2_13  los_1_2_2_2_13_1  0.6880996863878661
    blos_1_2_2_2_13  los_dt_1_2_2_2_13_0  0.8836755549248159
    blos_1_2_2_2_13  los_dt_1_2_2_2_13_1  0.8836755549248159
    blos_1_2_2_2_13  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_14  los_1_2_2_2_14_0  3.2260040489770754
    blos_1_2_2_2_14  los_1_2_2_2_14_1  3.2260040489770754
    blos_1_2_2_2_14  los_dt_1_2_2_2_14_0  3.427214348138357
    blos_1_2_2_2_14  los_dt_1_2_2_2_14_1  3.427214348138357
    blos_1_2_2_2_14  los_pick_1_2_2_2_0  1
    blos_1_2_2_2_15  los_1_2_2_2_15_0  4.7965935329037315
    blos_1_2_2_2_15  los_1_2_2_2_15_1  4.7965935329037315
    blos_1_2_2_2_15  los_dt_1_2_2_2_15_0  4.992045976799768
    blos_1_2_2_2_15  los_dt_1_2_2_2_15_1  4.992045976799768
    blos_1_2_2_2_15  los_pick_1_2_2_2_0  1
    blos_1_2_2_3_0  los_1_2_2_3_0_0  0.7010000000000001
    blos_1_2_2_3_0  los_1_2_2_3_0_1  0.7010000000000001
    blos_1_2_2_3_0  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_1  los_1_2_2_3_1_0  2.1825838080528914
    blos_1_2_2_3_1  los_1_2_2_3_1_1  2.1825838080528914
    blos_1_2_2_3_1  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_2  los_1_2_2_3_2_0  3.079346047324766
    blos_1_2_2_3_2  los_1_2_2_3_2_1  3.079346047324766
    blos_1_2_2_3_2  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_5  los_1_2_2_3_5_0  5.2873329753362714
    blos_1_2_2_3_5  los_1_2_2_3_5_1  5.2873329753362714
    blos_1_2_2_3_5  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_6  los_1_2_2_3_6_0  4.331
    blos_1_2_2_3_6  los_1_2_2_3_6_1  4.331
    blos_1_2_2_3_6  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_7  los_1_2_2_3_7_0  3.9762560237904045
    blos_1_2_2_3_7  los_1_2_2_3_7_1  3.9762560237904045
    blos_1_2_2_3_7  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_8  los_1_2_2_3_8_0  2.556077457106784
    blos_1_2_2_3_8  los_1_2_2_3_8_1  2.556077457106784
    blos_1_2_2_3_8  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_9  los_1_2_2_3_9_0  0.5310000000000001
    blos_1_2_2_3_9  los_1_2_2_3_9_1  0.5310000000000001
    blos_1_2_2_3_9  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_10  los_1_2_2_3_10_0  0.7553594894095377
    blos_1_2_2_3_10  los_1_2_2_3_10_1  0.7553594894095377
    blos_1_2_2_3_10  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_11  los_1_2_2_3_11_0  0.7773210136366033
    blos_1_2_2_3_11  los_1_2_2_3_11_1  0.7773210136366033
    blos_1_2_2_3_11  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_12  los_1_2_2_3_12_0  1.1167171132697034
    blos_1_2_2_3_12  los_1_2_2_3_12_1  1.1167171132697034
    blos_1_2_2_3_12  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_13  los_1_2_2_3_13_0  0.6880996863878661
    blos_1_2_2_3_13  los_1_2_2_3_13_1  0.6880996863878661
    blos_1_2_2_3_13  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_14  los_1_2_2_3_14_0  3.2260040489770754
    blos_1_2_2_3_14  los_1_2_2_3_14_1  3.2260040489770754
    blos_1_2_2_3_14  los_pick_1_2_2_3_0  1
    blos_1_2_2_3_15  los_1_2_2_3_15_0  4.7965935329037315
    blos_1_2_2_3_15  los_1_2_2_3_15_1  4.7965935329037315
    blos_1_2_2_3_15  los_pick_1_2_2_3_0  1
    bfro_0_1_0_0  front_pick_0_1_0  1
    bfro_0_1_1_0  front_0_1_1_0_0  3.2865257242972152
    bfro_0_1_1_0  front_0_1_1_1_0  2.351
    bfro_0_1_1_0  front_0_1_1_2_0  2.9915257242972157
    bfro_0_1_1_0  front_0_1_1_3_0  2.830474546632063
    bfro_0_1_1_0  front_0_1_1_4_0  1.9110000000000005
    bfro_0_1_1_0  front_0_1_1_5_0  2.060474546632062
    bfro_0_1_1_0  front_0_1_1_6_0  1.6578466024691798
    bfro_0_1_1_0  front_0_1_1_7_0  0.8109999999999999
    bfro_0_1_1_0  front_0_1_1_8_0  1.952846602469179
    bfro_0_1_1_0  front_0_1_1_9_0  2.5714295348648806
    bfro_0_1_1_0  front_0_1_1_10_0  2.501
    bfro_0_1_1_0  front_0_1_1_11_0  3.3414295348648806
    bfro_0_1_1_0  front_pick_0_1_1  1
    bfro_0_1_1_1  front_0_1_1_0_1  5.644521645118548
    bfro_0_1_1_1  front_0_1_1_1_1  4.979806980974965
    bfro_0_1_1_1  front_0_1_1_2_1  4.989102861221776
    bfro_0_1_1_1  front_0_1_1_3_1  4.459873449115493
    bfro_0_1_1_1  front_0_1_1_4_1  4.10980689831566
    bfro_0_1_1_1  front_0_1_1_5_1  5.145221001926155
    bfro_0_1_1_1  front_0_1_1_6_1  5.600278083457969
    bfro_0_1_1_1  front_0_1_1_7_1  5.765769785204393
    bfro_0_1_1_1  front_0_1_1_8_1  6.394673932667033
    bfro_0_1_1_1  front_0_1_1_9_1  6.108431154278277
    bfro_0_1_1_1  front_0_1_1_10_1  5.559621531421499
    bfro_0_1_1_1  front_0_1_1_11_1  6.0078159028595115
    bfro_0_1_1_1  front_pick_0_1_1  1
    bfro_0_1_1_2  front_0_1_1_0_2  5.1956816893435995
    bfro_0_1_1_2  front_0_1_1_1_2  5.0700535316260655
    bfro_0_1_1_2  front_0_1_1_2_2  4.800916131160765
    bfro_0_1_1_2  front_0_1_1_3_2  4.047660817255585
    bfro_0_1_1_2  front_0_1_1_4_2  4.700521046560651
    bfro_0_1_1_2  front_0_1_1_5_2  5.472045704343358
    bfro_0_1_1_2  front_0_1_1_6_2  5.57962382153527
    bfro_0_1_1_2  front_0_1_1_7_2  6.204474941649962
    bfro_0_1_1_2  front_0_1_1_8_2  6.381849518324412
    bfro_0_1_1_2  front_0_1_1_9_2  5.6514963571810855
    bfro_0_1_1_2  front_0_1_1_10_2  5.897512301532628
    bfro_0_1_1_2  front_0_1_1_11_2  5.94145983424496
    bfro_0_1_1_2  front_pick_0_1_1  1
    bfro_0_1_1_3  front_0_1_1_0_3  4.994671353324723
    bfro_0_1_1_3  front_0_1_1_1_3  5.003967233571531
    bfro_0_1_1_3  front_0_1_1_2_3  4.474737821465248
    bfro_0_1_1_3  front_0_1_1_3_3  4.124671270665415
    bfro_0_1_1_3  front_0_1_1_4_3  5.1600853742759085
    bfro_0_1_1_3  front_0_1_1_5_3  5.615142455807723
    bfro_0_1_1_3  front_0_1_1_6_3  5.780634157554148
    bfro_0_1_1_3  front_0_1_1_7_3  6.409538305016788
    bfro_0_1_1_3  front_0_1_1_8_3  6.1232955266280324
    bfro_0_1_1_3  front_0_1_1_9_3  5.5744859037712535
    bfro_0_1_1_3  front_0_1_1_10_3  6.022680275209266
    bfro_0_1_1_3  front_0_1_1_11_3  5.659386017468304
    bfro_0_1_1_3  front_pick_0_1_1  1
    bfro_0_1_1_4  front_0_1_1_0_4  5.055189159276309
    bfro_0_1_1_4  front_0_1_1_1_4  4.78605175881101
    bfro_0_1_1_4  front_0_1_1_2_4  4.032796444905832
    bfro_0_1_1_4  front_0_1_1_3_4  4.685656674210897
    bfro_0_1_1_4  front_0_1_1_4_4  5.457181331993603
    bfro_0_1_1_4  front_0_1_1_5_4  5.564759449185515
    bfro_0_1_1_4  front_0_1_1_6_4  6.189610569300207
    bfro_0_1_1_4  front_0_1_1_7_4  6.366985145974656
    bfro_0_1_1_4  front_0_1_1_8_4  5.63663198483133
    bfro_0_1_1_4  front_0_1_1_9_4  5.882647929182872
    bfro_0_1_1_4  front_0_1_1_10_4  5.926595461895206
    bfro_0_1_1_4  front_0_1_1_11_4  5.180817316993848
    bfro_0_1_1_4  front_pick_0_1_1  1
    bfro_0_1_1_5  front_0_1_1_0_5  1.9528466024691795
    bfro_0_1_1_5  front_0_1_1_1_5  2.5714295348648806
    bfro_0_1_1_5  front_0_1_1_2_5  2.501
    bfro_0_1_1_5  front_0_1_1_3_5  3.3414295348648806
    bfro_0_1_1_5  front_0_1_1_4_5  3.286525724297216
    bfro_0_1_1_5  front_0_1_1_5_5  2.351
    bfro_0_1_1_5  front_0_1_1_6_5  2.9915257242972157
    bfro_0_1_1_5  front_0_1_1_7_5  2.830474546632063
    bfro_0_1_1_5  front_0_1_1_8_5  1.9110000000000005
    bfro_0_1_1_5  front_0_1_1_9_5  2.060474546632063
    bfro_0_1_1_5  front_0_1_1_10_5  1.6578466024691807
    bfro_0_1_1_5  front_0_1_1_11_5  0.8109999999999999
    bfro_0_1_1_5  front_pick_0_1_1  1
    bfro_0_1_2_0  front_0_1_2_0_0  3.2865257242972152
    bfro_0_1_2_0  front_0_1_2_1_0  2.351
    bfro_0_1_2_0  front_0_1_2_2_0  2.9915257242972157
    bfro_0_1_2_0  front_0_1_2_3_0  2.830474546632063
    bfro_0_1_2_0  front_0_1_2_4_0  1.9110000000000005
    bfro_0_1_2_0  front_0_1_2_5_0  2.060474546632062
    bfro_0_1_2_0  front_0_1_2_6_0  1.6578466024691798
    bfro_0_1_2_0  front_0_1_2_7_0  0.8109999999999999
    bfro_0_1_2_0  front_0_1_2_8_0  1.952846602469179
    bfro_0_1_2_0  front_0_1_2_9_0  2.5714295348648806
    bfro_0_1_2_0  front_0_1_2_10_0  2.501
    bfro_0_1_2_0  front_0_1_2_11_0  3.3414295348648806
    bfro_0_1_2_0  front_pick_0_1_2  1
    bfro_0_1_2_1  front_0_1_2_0_1  5.644521645118548
    bfro_0_1_2_1  front_0_1_2_1_1  4.979806980974965
    bfro_0_1_2_1  front_0_1_2_2_1  4.989102861221776
    bfro_0_1_2_1  front_0_1_2_3_1  4.459873449115493
    bfro_0_1_2_1  front_0_1_2_4_1  4.10980689831566
    bfro_0_1_2_1  front_0_1_2_5_1  5.145221001926155
    bfro_0_1_2_1  front_0_1_2_6_1  5.600278083457969
    bfro_0_1_2_1  front_0_1_2_7_1  5.765769785204393
    bfro_0_1_2_1  front_0_1_2_8_1  6.394673932667033
    bfro_0_1_2_1  front_0_1_2_9_1  6.108431154278277
    bfro_0_1_2_1  front_0_1_2_10_1  5.559621531421499
    bfro_0_1_2_1  front_0_1_2_11_1  6.0078159028595115
    bfro_0_1_2_1  front_pick_0_1_2  1
    bfro_0_1_2_2  front_0_1_2_0_2  5.1956816893435995
    bfro_0_1_2_2  front_0_1_2_1_2  5.0700535316260655
    bfro_0_1_2_2  front_0_1_2_2_2  4.800916131160765
    bfro_0_1_2_2  front_0_1_2_3_2  4.047660817255585
    bfro_0_1_2_2  front_0_1_2_4_2  4.700521046560651
    bfro_0_1_2_2  front_0_1_2_5_2  5.472045704343358
    bfro_0_1_2_2  front_0_1_2_6_2  5.57962382153527
    bfro_0_1_2_2  front_0_1_2_7_2  6.204474941649962
    bfro_0_1_2_2  front_0_1_2_8_2  6.381849518324412
    bfro_0_1_2_2  front_0_1_2_9_2  5.6514963571810855
    bfro_0_1_2_2  front_0_1_2_10_2  5.897512301532628
    bfro_0_1_2_2  front_0_1_2_11_2  5.94145983424496
    bfro_0_1_2_2  front_pick_0_1_2  1
    bfro_0_1_2_3  front_0_1_2_0_3  4.994671353324723
    bfro_0_1_2_3  front_0_1_2_1_3  5.003967233571531
    bfro_0_1_2_3  front_0_1_2_2_3  4.474737821465248
    bfro_0_1_2_3  front_0_1_2_3_3  4.124671270665415
    bfro_0_1_2_3  front_0_1_2_4_3  5.1600853742759085
    bfro_0_1_2_3  front_0_1_2_5_3  5.615142455807723
    bfro_0_1_2_3  front_0_1_2_6_3  5.780634157554148
    bfro_0_1_2_3  front_0_1_2_7_3  6.409538305016788
    bfro_0_1_2_3  front_0_1_2_8_3  6.1232955266280324
    bfro_0_1_2_3  front_0_1_2_9_3  5.5744859037712535
    bfro_0_1_2_3  front_0_1_2_10_3  6.022680275209266
    bfro_0_1_2_3  front_0_1_2_11_3  5.659386017468304
    bfro_0_1_2_3  front_pick_0_1_2  1
    bfro_0_1_2_4  front_0_1_2_0_4  5.055189159276309
    bfro_0_1_2_4  front_0_1_2_1_4  4.78605175881101
    bfro_0_1_2_4  front_0_1_2_2_4  4.032796444905832
    bfro_0_1_2_4  front_0_1_2_3_4  4.685656674210897
    bfro_0_1_2_4  front_0_1_2_4_4  5.457181331993603
    bfro_0_1_2_4  front_0_1_2_5_4  5.564759449185515
    bfro_0_1_2_4  front_0_1_2_6_4  6.189610569300207
    bfro_0_1_2_4  front_0_1_2_7_4  6.366985145974656
    bfro_0_1_2_4  front_0_1_2_8_4  5.63663198483133
    bfro_0_1_2_4  front_0_1_2_9_4  5.882647929182872
    bfro_0_1_2_4  front_0_1_2_10_4  5.926595461895206
    bfro_0_1_2_4  front_0_1_2_11_4  5.180817316993848
    bfro_0_1_2_4  front_pick_0_1_2  1
    bfro_0_1_2_5  front_0_1_2_0_5  1.9528466024691795
    bfro_0_1_2_5  front_0_1_2_1_5  2.5714295348648806
    bfro_0_1_2_5  front_0_1_2_2_5  2.501
    bfro_0_1_2_5  front_0_1_2_3_5  3.3414295348648806
    bfro_0_1_2_5  front_0_1_2_4_5  3.286525724297216
    bfro_0_1_2_5  front_0_1_2_5_5  2.351
    bfro_0_1_2_5  front_0_1_2_6_5  2.9915257242972157
    bfro_0_1_2_5  front_0_1_2_7_5  2.830474546632063
    bfro_0_1_2_5  front_0_1_2_8_5  1.9110000000000005
    bfro_0_1_2_5  front_0_1_2_9_5  2.060474546632063
    bfro_0_1_2_5  front_0_1_2_10_5  1.6578466024691807
    bfro_0_1_2_5  front_0_1_2_11_5  0.8109999999999999
    bfro_0_1_2_5  front_pick_0_1_2  1
    bfro_0_1_3_0  front_0_1_3_0_0  3.2865257242972152
    bfro_0_1_3_0  front_0_1_3_1_0  2.351
    bfro_0_1_3_0  front_0_1_3_2_0  2.9915257242972157
    bfro_0_1_3_0  front_0_1_3_3_0  2.830474546632063
    bfro_0_1_3_0  front_0_1_3_4_0  1.9110000000000005
    bfro_0_1_3_0  front_0_1_3_5_0  2.060474546632062
    bfro_0_1_3_0  front_0_1_3_6_0  1.6578466024691798
    bfro_0_1_3_0  front_0_1_3_7_0  0.8109999999999999
    bfro_0_1_3_0  front_0_1_3_8_0  1.952846602469179
    bfro_0_1_3_0  front_0_1_3_9_0  2.5714295348648806
    bfro_0_1_3_0  front_0_1_3_10_0  2.501
    bfro_0_1_3_0  front_0_1_3_11_0  3.3414295348648806
    bfro_0_1_3_0  front_pick_0_1_3  1
    bfro_0_1_3_1  front_0_1_3_0_1  5.441268147966065
    bfro_0_1_3_1  front_0_1_3_1_1  4.776553483822482
    bfro_0_1_3_1  front_0_1_3_2_1  4.785849364069293
    bfro_0_1_3_1  front_0_1_3_3_1  4.25661995196301
    bfro_0_1_3_1  front_0_1_3_4_1  3.906553401163177
    bfro_0_1_3_1  front_0_1_3_5_1  4.941967504773672
    bfro_0_1_3_1  front_0_1_3_6_1  5.397024586305485
    bfro_0_1_3_1  front_0_1_3_7_1  5.56251628805191
    bfro_0_1_3_1  front_0_1_3_8_1  6.191420435514551
    bfro_0_1_3_1  front_0_1_3_9_1  5.905177657125794
    bfro_0_1_3_1  front_0_1_3_10_1  5.356368034269016
    bfro_0_1_3_1  front_0_1_3_11_1  5.804562405707029
    bfro_0_1_3_1  front_pick_0_1_3  1
    bfro_0_1_3_2  front_0_1_3_0_2  4.977563819841362
    bfro_0_1_3_2  front_0_1_3_1_2  4.851935662123827
    bfro_0_1_3_2  front_0_1_3_2_2  4.582798261658527
    bfro_0_1_3_2  front_0_1_3_3_2  3.829542947753347
    bfro_0_1_3_2  front_0_1_3_4_2  4.482403177058412
    bfro_0_1_3_2  front_0_1_3_5_2  5.253927834841121
    bfro_0_1_3_2  front_0_1_3_6_2  5.361505952033031
    bfro_0_1_3_2  front_0_1_3_7_2  5.986357072147724
    bfro_0_1_3_2  front_0_1_3_8_2  6.163731648822173
    bfro_0_1_3_2  front_0_1_3_9_2  5.433378487678848
    bfro_0_1_3_2  front_0_1_3_10_2  5.67939443203039
    bfro_0_1_3_2  front_0_1_3_11_2  5.723341964742723
    bfro_0_1_3_2  front_pick_0_1_3  1
    bfro_0_1_3_3  front_0_1_3_0_3  4.776553483822484
    bfro_0_1_3_3  front_0_1_3_1_3  4.785849364069293
    bfro_0_1_3_3  front_0_1_3_2_3  4.25661995196301
    bfro_0_1_3_3  front_0_1_3_3_3  3.906553401163177
    bfro_0_1_3_3  front_0_1_3_4_3  4.94196750477367
    bfro_0_1_3_3  front_0_1_3_5_3  5.397024586305485
    bfro_0_1_3_3  front_0_1_3_6_3  5.56251628805191
    bfro_0_1_3_3  front_0_1_3_7_3  6.191420435514551
    bfro_0_1_3_3  front_0_1_3_8_3  5.905177657125794
    bfro_0_1_3_3  front_0_1_3_9_3  5.356368034269016
    bfro_0_1_3_3  front_0_1_3_10_3  5.804562405707028
    bfro_0_1_3_3  front_0_1_3_11_3  5.441268147966065
    bfro_0_1_3_3  front_pick_0_1_3  1
    bfro_0_1_3_4  front_0_1_3_0_4  4.851935662123826
    bfro_0_1_3_4  front_0_1_3_1_4  4.582798261658527
    bfro_0_1_3_4  front_0_1_3_2_4  3.8295429477533482
    bfro_0_1_3_4  front_0_1_3_3_4  4.482403177058414
    bfro_0_1_3_4  front_0_1_3_4_4  5.25392783484112
    bfro_0_1_3_4  front_0_1_3_5_4  5.361505952033031
    bfro_0_1_3_4  front_0_1_3_6_4  5.986357072147724
    bfro_0_1_3_4  front_0_1_3_7_4  6.163731648822173
    bfro_0_1_3_4  front_0_1_3_8_4  5.433378487678847
    bfro_0_1_3_4  front_0_1_3_9_4  5.679394432030389
    bfro_0_1_3_4  front_0_1_3_10_4  5.723341964742723
    bfro_0_1_3_4  front_0_1_3_11_4  4.9775638198413645
    bfro_0_1_3_4  front_pick_0_1_3  1
    bfro_0_1_3_5  front_0_1_3_0_5  1.9528466024691795
    bfro_0_1_3_5  front_0_1_3_1_5  2.5714295348648806
    bfro_0_1_3_5  front_0_1_3_2_5  2.501
    bfro_0_1_3_5  front_0_1_3_3_5  3.3414295348648806
    bfro_0_1_3_5  front_0_1_3_4_5  3.286525724297216
    bfro_0_1_3_5  front_0_1_3_5_5  2.351
    bfro_0_1_3_5  front_0_1_3_6_5  2.9915257242972157
    bfro_0_1_3_5  front_0_1_3_7_5  2.830474546632063
    bfro_0_1_3_5  front_0_1_3_8_5  1.9110000000000005
    bfro_0_1_3_5  front_0_1_3_9_5  2.060474546632063
    bfro_0_1_3_5  front_0_1_3_10_5  1.6578466024691807
    bfro_0_1_3_5  front_0_1_3_11_5  0.8109999999999999
    bfro_0_1_3_5  front_pick_0_1_3  1
    bseg_1_0_0_0  seg_1_0_0_0_1  1.0099999999999998
    bseg_1_0_0_0  seg_any_1_0_0  1
    bseg_1_0_0_3  seg_1_0_0_3_1  1.6000000000000005
    bseg_1_0_0_3  seg_any_1_0_0  1
    bseg_1_0_1_0  seg_1_0_1_0_0  1.0099999999999998
    bseg_1_0_1_0  seg_1_0_1_0_1  1.0099999999999998
    bseg_1_0_1_0  seg_any_1_0_1  1
    bseg_1_0_1_1  seg_1_0_1_1_0  3.33
    bseg_1_0_1_1  seg_1_0_1_1_1  3.33
    bseg_1_0_1_1  seg_any_1_0_1  1
    bseg_1_0_1_3  seg_1_0_1_3_0  1.6000000000000005
    bseg_1_0_1_3  seg_1_0_1_3_1  1.6000000000000005
    bseg_1_0_1_3  seg_any_1_0_1  1
    bseg_1_0_2_0  seg_1_0_2_0_0  1.0099999999999998
    bseg_1_0_2_0  seg_1_0_2_0_1  1.0099999999999998
    bseg_1_0_2_0  seg_any_1_0_2  1
    bseg_1_0_2_1  seg_1_0_2_1_0  3.33
    bseg_1_0_2_1  seg_1_0_2_1_1  3.33
    bseg_1_0_2_1  seg_any_1_0_2  1
    bseg_1_0_2_3  seg_1_0_2_3_0  1.6000000000000005
    bseg_1_0_2_3  seg_1_0_2_3_1  1.6000000000000005
    bseg_1_0_2_3  seg_any_1_0_2  1
    bseg_1_1_0_1  seg_1_1_0_1_1  0.72
    bseg_1_1_0_1  seg_any_1_1_0  1
    bseg_1_1_0_2  seg_1_1_0_2_1  1.22
    bseg_1_1_0_2  seg_any_1_1_0  1
    bseg_1_1_1_0  seg_1_1_1_0_0  2.71
    bseg_1_1_1_0  seg_1_1_1_0_1  2.71
    bseg_1_1_1_0  seg_any_1_1_1  1
    bseg_1_1_1_1  seg_1_1_1_1_0  0.72
    bseg_1_1_1_1  seg_1_1_1_1_1  0.72
    bseg_1_1_1_1  seg_any_1_1_1  1
    bseg_1_1_1_2  seg_1_1_1_2_0  1.22
    bseg_1_1_1_2  seg_1_1_1_2_1  1.22
    bseg_1_1_1_2  seg_any_1_1_1  1
    bseg_1_1_1_3  seg_1_1_1_3_0  4.300000000000001
    bseg_1_1_1_3  seg_1_1_1_3_1  4.300000000000001
    bseg_1_1_1_3  seg_any_1_1_1  1
    bseg_1_1_2_0  seg_1_1_2_0_0  2.71
    bseg_1_1_2_0  seg_1_1_2_0_1  2.71
    bseg_1_1_2_0  seg_any_1_1_2  1
    bseg_1_1_2_1  seg_1_1_2_1_0  0.72
    bseg_1_1_2_1  seg_1_1_2_1_1  0.72
    bseg_1_1_2_1  seg_any_1_1_2  1
    bseg_1_1_2_2  seg_1_1_2_2_0  1.22
    bseg_1_1_2_2  seg_1_1_2_2_1  1.22
    bseg_1_1_2_2  seg_any_1_1_2  1
    bseg_1_1_2_3  seg_1_1_2_3_0  4.300000000000001
    bseg_1_1_2_3  seg_1_1_2_3_1  4.300000000000001
    bseg_1_1_2_3  seg_any_1_1_2  1
    bseg_1_2_0_0  seg_1_2_0_0_1  1.3098650661641544
    bseg_1_2_0_0  seg_any_1_2_0  1
    bseg_1_2_0_1  seg_1_2_0_1_1  0.7000000000000002
    bseg_1_2_0_1  seg_any_1_2_0  1
    bseg_1_2_0_2  seg_1_2_0_2_1  0.8884167881014694
    bseg_1_2_0_2  seg_any_1_2_0  1
    bseg_1_2_0_3  seg_1_2_0_3_1  0.8699999999999999
    bseg_1_2_0_3  seg_any_1_2_0  1
    bseg_1_2_1_0  seg_1_2_1_0_0  1.3098650661641544
    bseg_1_2_1_0  seg_1_2_1_0_1  1.3098650661641544
    bseg_1_2_1_0  seg_any_1_2_1  1
    bseg_1_2_1_1  seg_1_2_1_1_0  0.7000000000000002
    bseg_1_2_1_1  seg_1_2_1_1_1  0.7000000000000002
    bseg_1_2_1_1  seg_any_1_2_1  1
    bseg_1_2_1_2  seg_1_2_1_2_0  0.8884167881014694
    bseg_1_2_1_2  seg_1_2_1_2_1  0.8884167881014694
    bseg_1_2_1_2  seg_any_1_2_1  1
    bseg_1_2_1_3  seg_1_2_1_3_0  0.8699999999999999
    bseg_1_2_1_3  seg_1_2_1_3_1  0.8699999999999999
    bseg_1_2_1_3  seg_any_1_2_1  1
    bseg_1_2_1_4  seg_1_2_1_4_0  3.4320921735725705
    bseg_1_2_1_4  seg_1_2_1_4_1  3.4320921735725705
    bseg_1_2_1_4  seg_any_1_2_1  1
    bseg_1_2_2_0  seg_1_2_2_0_0  1.3098650661641544
    bseg_1_2_2_0  seg_1_2_2_0_1  1.3098650661641544
    bseg_1_2_2_0  seg_any_1_2_2  1
    bseg_1_2_2_1  seg_1_2_2_1_0  0.7000000000000002
    bseg_1_2_2_1  seg_1_2_2_1_1  0.7000000000000002
    bseg_1_2_2_1  seg_any_1_2_2  1
    bseg_1_2_2_2  seg_1_2_2_2_0  0.8884167881014694
    bseg_1_2_2_2  seg_1_2_2_2_1  0.8884167881014694
    bseg_1_2_2_2  seg_any_1_2_2  1
    bseg_1_2_2_3  seg_1_2_2_3_0  0.8699999999999999
    bseg_1_2_2_3  seg_1_2_2_3_1  0.8699999999999999
    bseg_1_2_2_3  seg_any_1_2_2  1
    bseg_1_2_2_4  seg_1_2_2_4_0  3.4320921735725705
    bseg_1_2_2_4  seg_1_2_2_4_1  3.4320921735725705
    bseg_1_2_2_4  seg_any_1_2_2  1
    bseg_2_0_0_0  seg_2_0_0_0_1  1.0099999999999998
    bseg_2_0_0_0  seg_any_2_0_0  1
    bseg_2_0_0_3  seg_2_0_0_3_1  1.6000000000000005
    bseg_2_0_0_3  seg_any_2_0_0  1
    bseg_2_0_1_0  seg_2_0_1_0_0  1.0099999999999998
    bseg_2_0_1_0  seg_2_0_1_0_1  1.0099999999999998
    bseg_2_0_1_0  seg_any_2_0_1  1
    bseg_2_0_1_1  seg_2_0_1_1_0  3.33
    bseg_2_0_1_1  seg_2_0_1_1_1  3.33
    bseg_2_0_1_1  seg_any_2_0_1  1
    bseg_2_0_1_3  seg_2_0_1_3_0  1.6000000000000005
    bseg_2_0_1_3  seg_2_0_1_3_1  1.6000000000000005
    bseg_2_0_1_3  seg_any_2_0_1  1
    bseg_2_0_2_0  seg_2_0_2_0_0  1.0099999999999998
    bseg_2_0_2_0  seg_2_0_2_0_1  1.0099999999999998
    bseg_2_0_2_0  seg_any_2_0_2  1
    bseg_2_0_2_1  seg_2_0_2_1_0  3.33
    bseg_2_0_2_1  seg_2_0_2_1_1  3.33
    bseg_2_0_2_1  seg_any_2_0_2  1
    bseg_2_0_2_3  seg_2_0_2_3_0  1.6000000000000005
    bseg_2_0_2_3  seg_2_0_2_3_1  1.6000000000000005
    bseg_2_0_2_3  seg_any_2_0_2  1
    bseg_2_1_0_1  seg_2_1_0_1_1  0.72
    bseg_2_1_0_1  seg_any_2_1_0  1
    bseg_2_1_0_2  seg_2_1_0_2_1  1.22
    bseg_2_1_0_2  seg_any_2_1_0  1
    bseg_2_1_1_0  seg_2_1_1_0_0  2.71
    bseg_2_1_1_0  seg_2_1_1_0_1  2.71
    bseg_2_1_1_0  seg_any_2_1_1  1
    bseg_2_1_1_1  seg_2_1_1_1_0  0.72
    bseg_2_1_1_1  seg_2_1_1_1_1  0.72
    bseg_2_1_1_1  seg_any_2_1_1  1
    bseg_2_1_1_2  seg_2_1_1_2_0  1.22
    bseg_2_1_1_2  seg_2_1_1_2_1  1.22
    bseg_2_1_1_2  seg_any_2_1_1  1
    bseg_2_1_1_3  seg_2_1_1_3_0  4.300000000000001
    bseg_2_1_1_3  seg_2_1_1_3_1  4.300000000000001
    bseg_2_1_1_3  seg_any_2_1_1  1
    bseg_2_1_2_0  seg_2_1_2_0_0  2.71
    bseg_2_1_2_0  seg_2_1_2_0_1  2.71
    bseg_2_1_2_0  seg_any_2_1_2  1
    bseg_2_1_2_1  seg_2_1_2_1_0  0.72
    bseg_2_1_2_1  seg_2_1_2_1_1  0.72
    bseg_2_1_2_1  seg_any_2_1_2  1
    bseg_2_1_2_2  seg_2_1_2_2_0  1.22
    bseg_2_1_2_2  seg_2_1_2_2_1  1.22
    bseg_2_1_2_2  seg_any_2_1_2  1
    bseg_2_1_2_3  seg_2_1_2_3_0  4.300000000000001
    bseg_2_1_2_3  seg_2_1_2_3_1  4.300000000000001
    bseg_2_1_2_3  seg_any_2_1_2  1
    bseg_2_2_0_0  seg_2_2_0_0_1  1.3098650661641544
    bseg_2_2_0_0  seg_any_2_2_0  1
    bseg_2_2_0_1  seg_2_2_0_1_1  0.7000000000000002
    bseg_2_2_0_1  seg_any_2_2_0  1
    bseg_2_2_0_2  seg_2_2_0_2_1  0.8884167881014694
    bseg_2_2_0_2  seg_any_2_2_0  1
    bseg_2_2_0_3  seg_2_2_0_3_1  0.8699999999999999
    bseg_2_2_0_3  seg_any_2_2_0  1
    bseg_2_2_1_0  seg_2_2_1_0_0  1.3098650661641544
    bseg_2_2_1_0  seg_2_2_1_0_1  1.3098650661641544
    bseg_2_2_1_0  seg_any_2_2_1  1
    bseg_2_2_1_1  seg_2_2_1_1_0  0.7000000000000002
    bseg_2_2_1_1  seg_2_2_1_1_1  0.7000000000000002
    bseg_2_2_1_1  seg_any_2_2_1  1
    bseg_2_2_1_2  seg_2_2_1_2_0  0.8884167881014694
    bseg_2_2_1_2  seg_2_2_1_2_1  0.8884167881014694
    bseg_2_2_1_2  seg_any_2_2_1  1
    bseg_2_2_1_3  seg_2_2_1_3_0  0.8699999999999999
    bseg_2_2_1_3  seg_2_2_1_3_1  0.8699999999999999
    bseg_2_2_1_3  seg_any_2_2_1  1
    bseg_2_2_1_4  seg_2_2_1_4_0  3.4320921735725705
    bseg_2_2_1_4  seg_2_2_1_4_1  3.4320921735725705
    bseg_2_2_1_4  seg_any_2_2_1  1
    bseg_2_2_2_0  seg_2_2_2_0_0  1.3098650661641544
    bseg_2_2_2_0  seg_2_2_2_0_1  1.3098650661641544
    bseg_2_2_2_0  seg_any_2_2_2  1
    bseg_2_2_2_1  seg_2_2_2_1_0  0.7000000000000002
    bseg_2_2_2_1  seg_2_2_2_1_1  0.7000000000000002
    bseg_2_2_2_1  seg_any_2_2_2  1
    bseg_2_2_2_2  seg_2_2_2_2_0  0.8884167881014694
    bseg_2_2_2_2  seg_2_2_2_2_1  0.8884167881014694
    bseg_2_2_2_2  seg_any_2_2_2  1
    bseg_2_2_2_3  seg_2_2_2_3_0  0.8699999999999999
    bseg_2_2_2_3  seg_2_2_2_3_1  0.8699999999999999
    bseg_2_2_2_3  seg_any_2_2_2  1
    bseg_2_2_2_4  seg_2_2_2_4_0  3.4320921735725705
    bseg_2_2_2_4  seg_2_2_2_4_1  3.4320921735725705
    bseg_2_2_2_4  seg_any_2_2_2  1
    bsweep_0_1_0_xp  sweep_0_1_0_xp_2  2.2490000000000006
    bsweep_0_1_0_xp  sweep_any_0_1_0  1
    bsweep_0_1_0_yp  sweep_0_1_0_yp_2  1.149
    bsweep_0_1_0_yp  sweep_any_0_1_0  1
    bsweep_0_2_0_xp  sweep_0_2_0_xp_2  2.2490000000000006
    bsweep_0_2_0_xp  sweep_any_0_2_0  1
    bsweep_0_2_0_yp  sweep_0_2_0_yp_2  1.149
    bsweep_0_2_0_yp  sweep_any_0_2_0  1
    bsweep_1_2_0_xp  sweep_1_2_0_xp_2  4.750000000000001
    bsweep_1_2_0_xp  sweep_any_1_2_0  1
    bsweep_0_1_1_xp  sweep_0_1_1_xp_0  2.2490000000000006
    bsweep_0_1_1_xp  sweep_0_1_1_xp_1  2.6890000000000005
    bsweep_0_1_1_xp  sweep_0_1_1_xp_2  2.2490000000000006
    bsweep_0_1_1_xp  sweep_any_0_1_1  1
    bsweep_0_1_1_xn  sweep_0_1_1_xn_0  2.839
    bsweep_0_1_1_xn  sweep_0_1_1_xn_1  3.279
    bsweep_0_1_1_xn  sweep_0_1_1_xn_2  2.839
    bsweep_0_1_1_xn  sweep_any_0_1_1  1
    bsweep_0_1_1_yp  sweep_0_1_1_yp_0  1.149
    bsweep_0_1_1_yp  sweep_0_1_1_yp_1  1.589
    bsweep_0_1_1_yp  sweep_0_1_1_yp_2  1.149
    bsweep_0_1_1_yp  sweep_any_0_1_1  1
    bsweep_0_1_1_yn  sweep_0_1_1_yn_0  2.689
    bsweep_0_1_1_yn  sweep_0_1_1_yn_1  3.129
    bsweep_0_1_1_yn  sweep_0_1_1_yn_2  2.689
    bsweep_0_1_1_yn  sweep_any_0_1_1  1
    bsweep_0_2_1_xp  sweep_0_2_1_xp_0  2.2490000000000006
    bsweep_0_2_1_xp  sweep_0_2_1_xp_1  2.6890000000000005
    bsweep_0_2_1_xp  sweep_0_2_1_xp_2  2.2490000000000006
    bsweep_0_2_1_xp  sweep_any_0_2_1  1
    bsweep_0_2_1_xn  sweep_0_2_1_xn_0  2.839
    bsweep_0_2_1_xn  sweep_0_2_1_xn_1  3.279
    bsweep_0_2_1_xn  sweep_0_2_1_xn_2  2.839
    bsweep_0_2_1_xn  sweep_any_0_2_1  1
    bsweep_0_2_1_yp  sweep_0_2_1_yp_0  1.149
    bsweep_0_2_1_yp  sweep_0_2_1_yp_1  1.589
    bsweep_0_2_1_yp  sweep_0_2_1_yp_2  1.149
    bsweep_0_2_1_yp  sweep_any_0_2_1  1
    bsweep_0_2_1_yn  sweep_0_2_1_yn_0  2.689
    bsweep_0_2_1_yn  sweep_0_2_1_yn_1  3.129
    bsweep_0_2_1_yn  sweep_0_2_1_yn_2  2.689
    bsweep_0_2_1_yn  sweep_any_0_2_1  1
    bsweep_1_2_1_xp  sweep_1_2_1_xp_0  4.750000000000001
    bsweep_1_2_1_xp  sweep_1_2_1_xp_1  5.630000000000001
    bsweep_1_2_1_xp  sweep_1_2_1_xp_2  4.750000000000001
    bsweep_1_2_1_xp  sweep_any_1_2_1  1
    bsweep_1_2_1_xn  sweep_1_2_1_xn_0  4.750000000000001
    bsweep_1_2_1_xn  sweep_1_2_1_xn_1  5.630000000000002
    bsweep_1_2_1_xn  sweep_1_2_1_xn_2  4.750000000000001
    bsweep_1_2_1_xn  sweep_any_1_2_1  1
    bsweep_1_2_1_yp  sweep_1_2_1_yp_0  3.5
    bsweep_1_2_1_yp  sweep_1_2_1_yp_1  4.38
    bsweep_1_2_1_yp  sweep_1_2_1_yp_2  3.5
    bsweep_1_2_1_yp  sweep_any_1_2_1  1
    bsweep_1_2_1_yn  sweep_1_2_1_yn_0  3.5
    bsweep_1_2_1_yn  sweep_1_2_1_yn_1  4.38
    bsweep_1_2_1_yn  sweep_1_2_1_yn_2  3.5
    bsweep_1_2_1_yn  sweep_any_1_2_1  1
    bsweep_0_1_2_xp  sweep_0_1_2_xp_0  2.2490000000000006
    bsweep_0_1_2_xp  sweep_0_1_2_xp_1  2.6890000000000005
    bsweep_0_1_2_xp  sweep_0_1_2_xp_2  2.2490000000000006
    bsweep_0_1_2_xp  sweep_any_0_1_2  1
    bsweep_0_1_2_xn  sweep_0_1_2_xn_0  2.839
    bsweep_0_1_2_xn  sweep_0_1_2_xn_1  3.279
    bsweep_0_1_2_xn  sweep_0_1_2_xn_2  2.839
    bsweep_0_1_2_xn  sweep_any_0_1_2  1
    bsweep_0_1_2_yp  sweep_0_1_2_yp_0  1.149
    bsweep_0_1_2_yp  sweep_0_1_2_yp_1  1.589
    bsweep_0_1_2_yp  sweep_0_1_2_yp_2  1.149
    bsweep_0_1_2_yp  sweep_any_0_1_2  1
    bsweep_0_1_2_yn  sweep_0_1_2_yn_0  2.689
    bsweep_0_1_2_yn  sweep_0_1_2_yn_1  3.129
    bsweep_0_1_2_yn  sweep_0_1_2_yn_2  2.689
    bsweep_0_1_2_yn  sweep_any_0_1_2  1
    bsweep_0_2_2_xp  sweep_0_2_2_xp_0  2.2490000000000006
    bsweep_0_2_2_xp  sweep_0_2_2_xp_1  2.6890000000000005
    bsweep_0_2_2_xp  sweep_0_2_2_xp_2  2.2490000000000006
    bsweep_0_2_2_xp  sweep_any_0_2_2  1
    bsweep_0_2_2_xn  sweep_0_2_2_xn_0  2.839
    bsweep_0_2_2_xn  sweep_0_2_2_xn_1  3.279
    bsweep_0_2_2_xn  sweep_0_2_2_xn_2  2.839
    bsweep_0_2_2_xn  sweep_any_0_2_2  1
    bsweep_0_2_2_yp  sweep_0_2_2_yp_0  1.149
    bsweep_0_2_2_yp  sweep_0_2_2_yp_1  1.589
    bsweep_0_2_2_yp  sweep_0_2_2_yp_2  1.149
    bsweep_0_2_2_yp  sweep_any_0_2_2  1
    bsweep_0_2_2_yn  sweep_0_2_2_yn_0  2.689
    bsweep_0_2_2_yn  sweep_0_2_2_yn_1  3.129
    bsweep_0_2_2_yn  sweep_0_2_2_yn_2  2.689
    bsweep_0_2_2_yn  sweep_any_0_2_2  1
    bsweep_1_2_2_xp  sweep_1_2_2_xp_0  4.750000000000001
    bsweep_1_2_2_xp  sweep_1_2_2_xp_1  5.630000000000001
    bsweep_1_2_2_xp  sweep_1_2_2_xp_2  4.750000000000001
    bsweep_1_2_2_xp  sweep_any_1_2_2  1
    bsweep_1_2_2_xn  sweep_1_2_2_xn_0  4.750000000000001
    bsweep_1_2_2_xn  sweep_1_2_2_xn_1  5.630000000000002
    bsweep_1_2_2_xn  sweep_1_2_2_xn_2  4.750000000000001
    bsweep_1_2_2_xn  sweep_any_1_2_2  1
    bsweep_1_2_2_yp  sweep_1_2_2_yp_0  3.5
    bsweep_1_2_2_yp  sweep_1_2_2_yp_1  4.38
    bsweep_1_2_2_yp  sweep_1_2_2_yp_2  3.5
    bsweep_1_2_2_yp  sweep_any_1_2_2  1
    bsweep_1_2_2_yn  sweep_1_2_2_yn_0  3.5
    bsweep_1_2_2_yn  sweep_1_2_2_yn_1  4.38
    bsweep_1_2_2_yn  sweep_1_2_2_yn_2  3.5
    bsweep_1_2_2_yn  sweep_any_1_2_2  1
    wq_0      wq_one    1
    wq_0      wcost_0_0_0  11.053476669229278
    wq_0      wcost_0_0_1  11.356333111921428
    wq_0      wcost_0_0_2  11.035085856887395
    wq_0      wcost_0_0_3  10.138641886592486
    wq_0      wcost_0_0_4  8.803476669229276
    wq_0      wcost_0_0_5  9.151492578105268
    wq_0      wcost_0_0_6  9.21107177359937
    wq_0      wcost_0_0_7  8.97314386328436
    wq_0      wcost_0_0_8  8.47393121468382
    wq_0      wcost_0_0_9  9.164485579466906
    wq_0      wcost_0_0_10  9.564625164192645
    wq_0      wcost_0_0_11  9.613432344360909
    wq_0      wcost_0_0_12  9.303476669229275
    wq_0      wcost_0_0_13  10.600581652848131
    wq_0      wcost_0_0_14  11.38863924748067
    wq_0      wcost_0_0_15  11.547674828103975
    wq_1      wq_one    1
    wq_1      wvisit_0  -1
    wq_1      wcost_1_0_0  8.66120725276462
    wq_1      wcost_1_0_1  9.635756673735127
    wq_1      wcost_1_0_2  9.948818628376454
    wq_1      wcost_1_0_3  9.552732272008152
    wq_1      wcost_1_0_4  8.507798161855526
    wq_1      wcost_1_0_5  8.891733616104814
    wq_1      wcost_1_0_6  8.727452369963327
    wq_1      wcost_1_0_7  8.039964753942902
    wq_1      wcost_1_0_8  6.93393452549189
    wq_1      wcost_1_0_9  6.952795911996623
    wq_1      wcost_1_0_10  6.718626287046998
    wq_1      wcost_1_0_11  6.267075853288659
    wq_1      wcost_1_0_12  5.666889070946436
    wq_1      wcost_1_0_13  6.928074509191995
    wq_1      wcost_1_0_14  7.939992545460124
    wq_1      wcost_1_0_15  8.548587831788845
    wq_2      wq_one    1
    wq_2      wN_left   3
    wq_2      wvisit_0  -1
    wq_2      wvisit_1  -1
    MARKER0023  'MARKER'  'INTEND'
    wN        wN_left   1
    wN        wN_0      1
    wN        wN_1      1
    wN        west_def  -1
    MARKER0024  'MARKER'  'INTORG'
    btar_0_1  target_0_1_0  1.581
    btar_0_1  target_0_1_1  3.1110000000000007
    btar_0_1  target_0_1_2  1.141
    btar_0_1  target_0_1_3  0.841
    btar_0_1  wvisit_0  1
    btar_0_1  wN_0      -1
    btar_0_2  target_0_2_0  1.581
    btar_0_2  target_0_2_1  3.1110000000000007
    btar_0_2  target_0_2_2  1.141
    btar_0_2  target_0_2_3  0.841
    btar_0_2  wvisit_0  1
    btar_0_2  wN_0      -2
    btar_0_3  target_0_3_0  1.581
    btar_0_3  target_0_3_1  3.1110000000000007
    btar_0_3  target_0_3_2  1.141
    btar_0_3  target_0_3_3  0.841
    btar_0_3  wvisit_0  1
    btar_0_3  wN_0      -3
    btar_1_2  target_1_2_0  0.09100000000000003
    btar_1_2  target_1_2_1  2.7510000000000003
    btar_1_2  target_1_2_2  2.591
    btar_1_2  target_1_2_3  1.2309999999999999
    btar_1_2  wvisit_1  1
    btar_1_2  wN_1      -2
    btar_1_3  target_1_3_0  0.09100000000000003
    btar_1_3  target_1_3_1  2.7510000000000003
    btar_1_3  target_1_3_2  2.591
    btar_1_3  target_1_3_3  1.2309999999999999
    btar_1_3  wvisit_1  1
    btar_1_3  wN_1      -3
    MARKER0025  'MARKER'  'INTEND'
    wc_0      wcost_0_0_0  -1
    wc_0      wcost_0_0_1  -1
    wc_0      wcost_0_0_2  -1
    wc_0      wcost_0_0_3  -1
    wc_0      wcost_0_0_4  -1
    wc_0      wcost_0_0_5  -1
    wc_0      wcost_0_0_6  -1
    wc_0      wcost_0_0_7  -1
    wc_0      wcost_0_0_8  -1
    wc_0      wcost_0_0_9  -1
    wc_0      wcost_0_0_10  -1
    wc_0      wcost_0_0_11  -1
    wc_0      wcost_0_0_12  -1
    wc_0      wcost_0_0_13  -1
    wc_0      wcost_0_0_14  -1
    wc_0      wcost_0_0_15  -1
    wc_0      west_def  -1
    wc_1      wcost_1_0_0  -1
    wc_1      wcost_1_0_1  -1
    wc_1      wcost_1_0_2  -1
    wc_1      wcost_1_0_3  -1
    wc_1      wcost_1_0_4  -1
    wc_1      wcost_1_0_5  -1
    wc_1      wcost_1_0_6  -1
    wc_1      wcost_1_0_7  -1
    wc_1      wcost_1_0_8  -1
    wc_1      wcost_1_0_9  -1
    wc_1      wcost_1_0_10  -1
    wc_1      wcost_1_0_11  -1
    wc_1      wcost_1_0_12  -1
    wc_1      wcost_1_0_13  -1
    wc_1      wcost_1_0_14  -1
    wc_1      wcost_1_0_15  -1
    wc_1      west_def  -1
    west      obj       1
    west      west_def  1
    dpsiabs_0_0  obj       0.1
    dpsiabs_0_0  dpsiabs_p_0_0  1
    dpsiabs_0_0  dpsiabs_n_0_0  1
    dpsiabs_0_1  obj       0.1
    dpsiabs_0_1  dpsiabs_p_0_1  1
    dpsiabs_0_1  dpsiabs_n_0_1  1
    dpsiabs_0_2  obj       0.1
    dpsiabs_0_2  dpsiabs_p_0_2  1
    dpsiabs_0_2  dpsiabs_n_0_2  1
    aabs_1_0  obj       0.1
    aabs_1_0  aabs_p_1_0  1
    aabs_1_0  aabs_n_1_0  1
    dpsiabs_1_0  obj       0.1
    dpsiabs_1_0  dpsiabs_p_1_0  1
    dpsiabs_1_0  dpsiabs_n_1_0  1
    aabs_1_1  obj       0.1
    aabs_1_1  aabs_p_1_1  1
    aabs_1_1  aabs_n_1_1  1
    dpsiabs_1_1  obj       0.1
    dpsiabs_1_1  dpsiabs_p_1_1  1
    dpsiabs_1_1  dpsiabs_n_1_1  1
    aabs_1_2  obj       0.1
    aabs_1_2  aabs_p_1_2  1
    aabs_1_2  aabs_n_1_2  1
    dpsiabs_1_2  obj       0.1
    dpsiabs_1_2  dpsiabs_p_1_2  1
    dpsiabs_1_2  dpsiabs_n_1_2  1
    aabs_2_0  obj       0.1
    aabs_2_0  aabs_p_2_0  1
    aabs_2_0  aabs_n_2_0  1
    dpsiabs_2_0  obj       0.1
    dpsiabs_2_0  dpsiabs_p_2_0  1
    dpsiabs_2_0  dpsiabs_n_2_0  1
    aabs_2_1  obj       0.1
    aabs_2_1  aabs_p_2_1  1
    aabs_2_1  aabs_n_2_1  1
    dpsiabs_2_1  obj       0.1
    dpsiabs_2_1  dpsiabs_p_2_1  1
    dpsiabs_2_1  dpsiabs_n_2_1  1
    aabs_2_2  obj       0.1
    aabs_2_2  aabs_p_2_2  1
    aabs_2_2  aabs_n_2_2  1
    dpsiabs_2_2  obj       0.1
    dpsiabs_2_2  dpsiabs_p_2_2  1
    dpsiabs_2_2  dpsiabs_n_2_2  1
RHS
    RHS       ori_onehot_0_0  1
    RHS       ori_onehot_0_1  1
    RHS       ori_onehot_0_2  1
    RHS       ori_onehot_0_3  1
    RHS       ori_onehot_1_0  1
    RHS       ori_onehot_1_1  1
    RHS       ori_onehot_1_2  1
    RHS       ori_onehot_1_3  1
    RHS       dyn_x_up_1_1_0  0.88
    RHS       dyn_x_lo_1_1_0  1.76
    RHS       dyn_y_up_1_1_0  0.88
    RHS       dyn_y_lo_1_1_0  0.88
    RHS       dyn_x_up_1_1_1  0.88
    RHS       dyn_x_lo_1_1_1  1.642102355330306
    RHS       dyn_y_up_1_1_1  0.88
    RHS       dyn_y_lo_1_1_1  1.3199999999999998
    RHS       dyn_x_up_1_1_2  0.88
    RHS       dyn_x_lo_1_1_2  1.32
    RHS       dyn_y_up_1_1_2  0.88
    RHS       dyn_y_lo_1_1_2  1.642102355330306
    RHS       dyn_x_up_1_1_3  0.88
    RHS       dyn_x_lo_1_1_3  0.88
    RHS       dyn_y_up_1_1_3  0.88
    RHS       dyn_y_lo_1_1_3  1.76
    RHS       dyn_x_up_1_1_4  1.3199999999999998
    RHS       dyn_x_lo_1_1_4  0.88
    RHS       dyn_y_up_1_1_4  0.88
    RHS       dyn_y_lo_1_1_4  1.642102355330306
    RHS       dyn_x_up_1_1_5  1.642102355330306
    RHS       dyn_x_lo_1_1_5  0.88
    RHS       dyn_y_up_1_1_5  0.88
    RHS       dyn_y_lo_1_1_5  1.3199999999999998
    RHS       dyn_x_up_1_1_6  1.76
    RHS       dyn_x_lo_1_1_6  0.88
    RHS       dyn_y_up_1_1_6  0.88
    RHS       dyn_y_lo_1_1_6  0.88
    RHS       dyn_x_up_1_1_7  1.642102355330306
    RHS       dyn_x_lo_1_1_7  0.88
    RHS       dyn_y_up_1_1_7  1.3199999999999998
    RHS       dyn_y_lo_1_1_7  0.88
    RHS       dyn_x_up_1_1_8  1.3200000000000003
    RHS       dyn_x_lo_1_1_8  0.88
    RHS       dyn_y_up_1_1_8  1.6421023553303058
    RHS       dyn_y_lo_1_1_8  0.88
    RHS       dyn_x_up_1_1_9  0.88
    RHS       dyn_x_lo_1_1_9  0.88
    RHS       dyn_y_up_1_1_9  1.76
    RHS       dyn_y_lo_1_1_9  0.88
    RHS       dyn_x_up_1_1_10  0.88
    RHS       dyn_x_lo_1_1_10  1.32
    RHS       dyn_y_up_1_1_10  1.642102355330306
    RHS       dyn_y_lo_1_1_10  0.88
    RHS       dyn_x_up_1_1_11  0.88
    RHS       dyn_x_lo_1_1_11  1.6421023553303058
    RHS       dyn_y_up_1_1_11  1.3200000000000003
    RHS       dyn_y_lo_1_1_11  0.88
    RHS       dyn_x_up_1_2_0  0.88
    RHS       dyn_x_lo_1_2_0  1.76
    RHS       dyn_y_up_1_2_0  0.88
    RHS       dyn_y_lo_1_2_0  0.88
    RHS       dyn_x_up_1_2_1  0.88
    RHS       dyn_x_lo_1_2_1  1.642102355330306
    RHS       dyn_y_up_1_2_1  0.88
    RHS       dyn_y_lo_1_2_1  1.3199999999999998
    RHS       dyn_x_up_1_2_2  0.88
    RHS       dyn_x_lo_1_2_2  1.32
    RHS       dyn_y_up_1_2_2  0.88
    RHS       dyn_y_lo_1_2_2  1.642102355330306
    RHS       dyn_x_up_1_2_3  0.88
    RHS       dyn_x_lo_1_2_3  0.88
    RHS       dyn_y_up_1_2_3  0.88
    RHS       dyn_y_lo_1_2_3  1.76
    RHS       dyn_x_up_1_2_4  1.3199999999999998
    RHS       dyn_x_lo_1_2_4  0.88
    RHS       dyn_y_up_1_2_4  0.88
    RHS       dyn_y_lo_1_2_4  1.642102355330306
    RHS       dyn_x_up_1_2_5  1.642102355330306
    RHS       dyn_x_lo_1_2_5  0.88
    RHS       dyn_y_up_1_2_5  0.88
    RHS       dyn_y_lo_1_2_5  1.3199999999999998
    RHS       dyn_x_up_1_2_6  1.76
    RHS       dyn_x_lo_1_2_6  0.88
    RHS       dyn_y_up_1_2_6  0.88
    RHS       dyn_y_lo_1_2_6  0.88
    RHS       dyn_x_up_1_2_7  1.642102355330306
    RHS       dyn_x_lo_1_2_7  0.88
    RHS       dyn_y_up_1_2_7  1.3199999999999998
    RHS       dyn_y_lo_1_2_7  0.88
    RHS       dyn_x_up_1_2_8  1.3200000000000003
    RHS       dyn_x_lo_1_2_8  0.88
    RHS       dyn_y_up_1_2_8  1.6421023553303058
    RHS       dyn_y_lo_1_2_8  0.88
    RHS       dyn_x_up_1_2_9  0.88
    RHS       dyn_x_lo_1_2_9  0.88
    RHS       dyn_y_up_1_2_9  1.76
    RHS       dyn_y_lo_1_2_9  0.88
    RHS       dyn_x_up_1_2_10  0.88
    RHS       dyn_x_lo_1_2_10  1.32
    RHS       dyn_y_up_1_2_10  1.642102355330306
    RHS       dyn_y_lo_1_2_10  0.88
    RHS       dyn_x_up_1_2_11  0.88
    RHS       dyn_x_lo_1_2_11  1.6421023553303058
    RHS       dyn_y_up_1_2_11  1.3200000000000003
    RHS       dyn_y_lo_1_2_11  0.88
    RHS       ori_onehot_2_0  1
    RHS       ori_onehot_2_1  1
    RHS       ori_onehot_2_2  1
    RHS       ori_onehot_2_3  1
    RHS       dyn_x_up_2_1_0  0.88
    RHS       dyn_x_lo_2_1_0  1.76
    RHS       dyn_y_up_2_1_0  0.88
    RHS       dyn_y_lo_2_1_0  0.88
    RHS       dyn_x_up_2_1_1  0.88
    RHS       dyn_x_lo_2_1_1  1.642102355330306
    RHS       dyn_y_up_2_1_1  0.88
    RHS       dyn_y_lo_2_1_1  1.3199999999999998
    RHS       dyn_x_up_2_1_2  0.88
    RHS       dyn_x_lo_2_1_2  1.32
    RHS       dyn_y_up_2_1_2  0.88
    RHS       dyn_y_lo_2_1_2  1.642102355330306
    RHS       dyn_x_up_2_1_3  0.88
    RHS       dyn_x_lo_2_1_3  0.88
    RHS       dyn_y_up_2_1_3  0.88
    RHS       dyn_y_lo_2_1_3  1.76
    RHS       dyn_x_up_2_1_4  1.3199999999999998
    RHS       dyn_x_lo_2_1_4  0.88
    RHS       dyn_y_up_2_1_4  0.88
    RHS       dyn_y_lo_2_1_4  1.642102355330306
    RHS       dyn_x_up_2_1_5  1.642102355330306
    RHS       dyn_x_lo_2_1_5  0.88
    RHS       dyn_y_up_2_1_5  0.88
    RHS       dyn_y_lo_2_1_5  1.3199999999999998
    RHS       dyn_x_up_2_1_6  1.76
    RHS       dyn_x_lo_2_1_6  0.88
    RHS       dyn_y_up_2_1_6  0.88
    RHS       dyn_y_lo_2_1_6  0.88
    RHS       dyn_x_up_2_1_7  1.642102355330306
    RHS       dyn_x_lo_2_1_7  0.88
    RHS       dyn_y_up_2_1_7  1.3199999999999998
    RHS       dyn_y_lo_2_1_7  0.88
    RHS       dyn_x_up_2_1_8  1.3200000000000003
    RHS       dyn_x_lo_2_1_8  0.88
    RHS       dyn_y_up_2_1_8  1.6421023553303058
    RHS       dyn_y_lo_2_1_8  0.88
    RHS       dyn_x_up_2_1_9  0.88
    RHS       dyn_x_lo_2_1_9  0.88
    RHS       dyn_y_up_2_1_9  1.76
    RHS       dyn_y_lo_2_1_9  0.88
    RHS       dyn_x_up_2_1_10  0.88
    RHS       dyn_x_lo_2_1_10  1.32
    RHS       dyn_y_up_2_1_10  1.642102355330306
    RHS       dyn_y_lo_2_1_10  0.88
    RHS       dyn_x_up_2_1_11  0.88
    RHS       dyn_x_lo_2_1_11  1.6421023553303058
    RHS       dyn_y_up_2_1_11  1.3200000000000003
    RHS       dyn_y_lo_2_1_11  0.88
    RHS       dyn_x_up_2_2_0  0.88
    RHS       dyn_x_lo_2_2_0  1.76
    RHS       dyn_y_up_2_2_0  0.88
    RHS       dyn_y_lo_2_2_0  0.88
    RHS       dyn_x_up_2_2_1  0.88
    RHS       dyn_x_lo_2_2_1  1.642102355330306
    RHS       dyn_y_up_2_2_1  0.88
    RHS       dyn_y_lo_2_2_1  1.3199999999999998
    RHS       dyn_x_up_2_2_2  0.88
    RHS       dyn_x_lo_2_2_2  1.32
    RHS       dyn_y_up_2_2_2  0.88
    RHS       dyn_y_lo_2_2_2  1.642102355330306
    RHS       dyn_x_up_2_2_3  0.88
    RHS       dyn_x_lo_2_2_3  0.88
    RHS       dyn_y_up_2_2_3  0.88
    RHS       dyn_y_lo_2_2_3  1.76
    RHS       dyn_x_up_2_2_4  1.3199999999999998
    RHS       dyn_x_lo_2_2_4  0.88
    RHS       dyn_y_up_2_2_4  0.88
    RHS       dyn_y_lo_2_2_4  1.642102355330306
    RHS       dyn_x_up_2_2_5  1.642102355330306
    RHS       dyn_x_lo_2_2_5  0.88
    RHS       dyn_y_up_2_2_5  0.88
    RHS       dyn_y_lo_2_2_5  1.3199999999999998
    RHS       dyn_x_up_2_2_6  1.76
    RHS       dyn_x_lo_2_2_6  0.88
    RHS       dyn_y_up_2_2_6  0.88
    RHS       dyn_y_lo_2_2_6  0.88
    RHS       dyn_x_up_2_2_7  1.642102355330306
    RHS       dyn_x_lo_2_2_7  0.88
    RHS       dyn_y_up_2_2_7  1.3199999999999998
    RHS       dyn_y_lo_2_2_7  0.88
    RHS       dyn_x_up_2_2_8  1.3200000000000003
    RHS       dyn_x_lo_2_2_8  0.88
    RHS       dyn_y_up_2_2_8  1.6421023553303058
    RHS       dyn_y_lo_2_2_8  0.88
    RHS       dyn_x_up_2_2_9  0.88
    RHS       dyn_x_lo_2_2_9  0.88
    RHS       dyn_y_up_2_2_9  1.76
    RHS       dyn_y_lo_2_2_9  0.88
    RHS       dyn_x_up_2_2_10  0.88
    RHS       dyn_x_lo_2_2_10  1.32
    RHS       dyn_y_up_2_2_10  1.642102355330306
    RHS       dyn_y_lo_2_2_10  0.88
    RHS       dyn_x_up_2_2_11  0.88
    RHS       dyn_x_lo_2_2_11  1.6421023553303058
    RHS       dyn_y_up_2_2_11  1.3200000000000003
    RHS       dyn_y_lo_2_2_11  0.88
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
    RHS       lead_x_up_2_1_0  0.44
    RHS       lead_x_lo_2_1_0  0.88
    RHS       lead_y_up_2_1_0  0.44
    RHS       lead_y_lo_2_1_0  0.44
    RHS       lead_x_up_2_1_1  0.44
    RHS       lead_x_lo_2_1_1  0.821051177665153
    RHS       lead_y_up_2_1_1  0.44
    RHS       lead_y_lo_2_1_1  0.6599999999999999
    RHS       lead_x_up_2_1_2  0.44
    RHS       lead_x_lo_2_1_2  0.66
    RHS       lead_y_up_2_1_2  0.44
    RHS       lead_y_lo_2_1_2  0.821051177665153
    RHS       lead_x_up_2_1_3  0.44
    RHS       lead_x_lo_2_1_3  0.44
    RHS       lead_y_up_2_1_3  0.44
    RHS       lead_y_lo_2_1_3  0.88
    RHS       lead_x_up_2_1_4  0.6599999999999999
    RHS       lead_x_lo_2_1_4  0.44
    RHS       lead_y_up_2_1_4  0.44
    RHS       lead_y_lo_2_1_4  0.821051177665153
    RHS       lead_x_up_2_1_5  0.821051177665153
    RHS       lead_x_lo_2_1_5  0.44
    RHS       lead_y_up_2_1_5  0.44
    RHS       lead_y_lo_2_1_5  0.6599999999999999
    RHS       lead_x_up_2_1_6  0.88
    RHS       lead_x_lo_2_1_6  0.44
    RHS       lead_y_up_2_1_6  0.44
    RHS       lead_y_lo_2_1_6  0.44
    RHS       lead_x_up_2_1_7  0.821051177665153
    RHS       lead_x_lo_2_1_7  0.44
    RHS       lead_y_up_2_1_7  0.6599999999999999
    RHS       lead_y_lo_2_1_7  0.44
    RHS       lead_x_up_2_1_8  0.6600000000000001
    RHS       lead_x_lo_2_1_8  0.44
    RHS       lead_y_up_2_1_8  0.8210511776651529
    RHS       lead_y_lo_2_1_8  0.44
    RHS       lead_x_up_2_1_9  0.44
    RHS       lead_x_lo_2_1_9  0.44
    RHS       lead_y_up_2_1_9  0.88
    RHS       lead_y_lo_2_1_9  0.44
    RHS       lead_x_up_2_1_10  0.44
    RHS       lead_x_lo_2_1_10  0.66
    RHS       lead_y_up_2_1_10  0.821051177665153
    RHS       lead_y_lo_2_1_10  0.44
    RHS       lead_x_up_2_1_11  0.44
    RHS       lead_x_lo_2_1_11  0.8210511776651529
    RHS       lead_y_up_2_1_11  0.6600000000000001
    RHS       lead_y_lo_2_1_11  0.44
    RHS       lead_x_up_2_2_0  0.44
    RHS       lead_x_lo_2_2_0  0.88
    RHS       lead_y_up_2_2_0  0.44
    RHS       lead_y_lo_2_2_0  0.44
    RHS       lead_x_up_2_2_1  0.44
    RHS       lead_x_lo_2_2_1  0.821051177665153
    RHS       lead_y_up_2_2_1  0.44
    RHS       lead_y_lo_2_2_1  0.6599999999999999
    RHS       lead_x_up_2_2_2  0.44
    RHS       lead_x_lo_2_2_2  0.66
    RHS       lead_y_up_2_2_2  0.44
    RHS       lead_y_lo_2_2_2  0.821051177665153
    RHS       lead_x_up_2_2_3  0.44
    RHS       lead_x_lo_2_2_3  0.44
    RHS       lead_y_up_2_2_3  0.44
    RHS       lead_y_lo_2_2_3  0.88
    RHS       lead_x_up_2_2_4  0.6599999999999999
    RHS       lead_x_lo_2_2_4  0.44
    RHS       lead_y_up_2_2_4  0.44
    RHS       lead_y_lo_2_2_4  0.821051177665153
    RHS       lead_x_up_2_2_5  0.821051177665153
    RHS       lead_x_lo_2_2_5  0.44
    RHS       lead_y_up_2_2_5  0.44
    RHS       lead_y_lo_2_2_5  0.6599999999999999
    RHS       lead_x_up_2_2_6  0.88
    RHS       lead_x_lo_2_2_6  0.44
    RHS       lead_y_up_2_2_6  0.44
    RHS       lead_y_lo_2_2_6  0.44
    RHS       lead_x_up_2_2_7  0.821051177665153
    RHS       lead_x_lo_2_2_7  0.44
    RHS       lead_y_up_2_2_7  0.6599999999999999
    RHS       lead_y_lo_2_2_7  0.44
    RHS       lead_x_up_2_2_8  0.6600000000000001
    RHS       lead_x_lo_2_2_8  0.44
    RHS       lead_y_up_2_2_8  0.8210511776651529
    RHS       lead_y_lo_2_2_8  0.44
    RHS       lead_x_up_2_2_9  0.44
    RHS       lead_x_lo_2_2_9  0.44
    RHS       lead_y_up_2_2_9  0.88
    RHS       lead_y_lo_2_2_9  0.44
    RHS       lead_x_up_2_2_10  0.44
    RHS       lead_x_lo_2_2_10  0.66
    RHS       lead_y_up_2_2_10  0.821051177665153
    RHS       lead_y_lo_2_2_10  0.44
    RHS       lead_x_up_2_2_11  0.44
    RHS       lead_x_lo_2_2_11  0.8210511776651529
    RHS       lead_y_up_2_2_11  0.6600000000000001
    RHS       lead_y_lo_2_2_11  0.44
    RHS       disc2_0_0  3.141592653589793
    RHS       disc_excl_0_0  1
    RHS       disc1_0_1  3.141592653589793
    RHS       disc2_0_1  3.141592653589793
    RHS       disc_excl_0_1  1
    RHS       disc1_0_2  3.141592653589793
    RHS       disc2_0_2  3.141592653589793
    RHS       disc_excl_0_2  1
    RHS       disc_excl_1_0  1
    RHS       disc1_1_1  3.141592653589793
    RHS       disc2_1_1  3.141592653589793
    RHS       disc_excl_1_1  1
    RHS       disc1_1_2  3.141592653589793
    RHS       disc2_1_2  3.141592653589793
    RHS       disc_excl_1_2  1
    RHS       disc1_2_0  3.141592653589793
    RHS       disc_excl_2_0  1
    RHS       disc1_2_1  3.141592653589793
    RHS       disc2_2_1  3.141592653589793
    RHS       disc_excl_2_1  1
    RHS       disc1_2_2  3.141592653589793
    RHS       disc2_2_2  3.141592653589793
    RHS       disc_excl_2_2  1
    RHS       indeg_1_0  1
    RHS       indeg_2_0  1
    RHS       outdeg_0_0  1
    RHS       outdeg_1_0  1
    RHS       indeg_1_1  1
    RHS       indeg_2_1  1
    RHS       outdeg_0_1  1
    RHS       outdeg_1_1  1
    RHS       indeg_1_2  1
    RHS       indeg_2_2  1
    RHS       outdeg_0_2  1
    RHS       outdeg_1_2  1
    RHS       indeg_1_3  1
    RHS       indeg_2_3  1
    RHS       outdeg_0_3  1
    RHS       outdeg_1_3  1
    RHS       cone_0_1_1_0_0  6.793051448594429
    RHS       cone_0_1_1_0_1  2.774399460392121
    RHS       cone_0_1_1_0_5  4.125693204938358
    RHS       cone_0_1_1_1_0  4.922000000000001
    RHS       cone_0_1_1_1_5  5.362859069729763
    RHS       cone_0_1_1_2_0  6.203051448594431
    RHS       cone_0_1_1_2_5  5.2219999999999995
    RHS       cone_0_1_1_3_0  5.880949093264124
    RHS       cone_0_1_1_3_5  6.902859069729762
    RHS       cone_0_1_1_4_0  4.042000000000002
    RHS       cone_0_1_1_4_5  6.79305144859443
    RHS       cone_0_1_1_5_0  4.340949093264125
    RHS       cone_0_1_1_5_3  2.6859123370709623
    RHS       cone_0_1_1_5_4  2.6148750685260516
    RHS       cone_0_1_1_5_5  4.922000000000001
    RHS       cone_0_1_1_6_0  3.53569320493836
    RHS       cone_0_1_1_6_1  2.6859123370709628
    RHS       cone_0_1_1_6_2  2.6148750685260516
    RHS       cone_0_1_1_6_3  3.0168957405638124
    RHS       cone_0_1_1_6_4  3.8645773087554436
    RHS       cone_0_1_1_6_5  6.203051448594431
    RHS       cone_0_1_1_7_0  1.8419999999999999
    RHS       cone_0_1_1_7_1  3.016895740563817
    RHS       cone_0_1_1_7_2  3.864577308755439
    RHS       cone_0_1_1_7_3  4.274704035489093
    RHS       cone_0_1_1_7_4  4.219326462104337
    RHS       cone_0_1_1_7_5  5.880949093264127
    RHS       cone_0_1_1_8_0  4.125693204938359
    RHS       cone_0_1_1_8_1  4.274704035489093
    RHS       cone_0_1_1_8_2  4.219326462104337
    RHS       cone_0_1_1_8_3  3.702218478711585
    RHS       cone_0_1_1_8_4  2.758620139817679
    RHS       cone_0_1_1_8_5  4.042000000000001
    RHS       cone_0_1_1_9_0  5.362859069729762
    RHS       cone_0_1_1_9_1  3.7022184787115844
    RHS       cone_0_1_1_9_2  2.7586201398176846
    RHS       cone_0_1_1_9_3  2.604599232998028
    RHS       cone_0_1_1_9_4  3.250652028520771
    RHS       cone_0_1_1_9_5  4.3409490932641255
    RHS       cone_0_1_1_10_0  5.2219999999999995
    RHS       cone_0_1_1_10_1  2.6045992329980208
    RHS       cone_0_1_1_10_2  3.2506520285207774
    RHS       cone_0_1_1_10_3  3.5009879758740503
    RHS       cone_0_1_1_10_4  3.3385470939454365
    RHS       cone_0_1_1_10_5  3.5356932049383616
    RHS       cone_0_1_1_11_0  6.90285906972976
    RHS       cone_0_1_1_11_1  3.50098797587405
    RHS       cone_0_1_1_11_2  3.33854709394544
    RHS       cone_0_1_1_11_3  2.774399460392125
    RHS       cone_0_1_1_11_5  1.8419999999999999
    RHS       cone_0_1_2_0_0  6.793051448594429
    RHS       cone_0_1_2_0_1  2.774399460392121
    RHS       cone_0_1_2_0_5  4.125693204938358
    RHS       cone_0_1_2_1_0  4.922000000000001
    RHS       cone_0_1_2_1_5  5.362859069729763
    RHS       cone_0_1_2_2_0  6.203051448594431
    RHS       cone_0_1_2_2_5  5.2219999999999995
    RHS       cone_0_1_2_3_0  5.880949093264124
    RHS       cone_0_1_2_3_5  6.902859069729762
    RHS       cone_0_1_2_4_0  4.042000000000002
    RHS       cone_0_1_2_4_5  6.79305144859443
    RHS       cone_0_1_2_5_0  4.340949093264125
    RHS       cone_0_1_2_5_3  2.6859123370709623
    RHS       cone_0_1_2_5_4  2.6148750685260516
    RHS       cone_0_1_2_5_5  4.922000000000001
    RHS       cone_0_1_2_6_0  3.53569320493836
    RHS       cone_0_1_2_6_1  2.6859123370709628
    RHS       cone_0_1_2_6_2  2.6148750685260516
    RHS       cone_0_1_2_6_3  3.0168957405638124
    RHS       cone_0_1_2_6_4  3.8645773087554436
    RHS       cone_0_1_2_6_5  6.203051448594431
    RHS       cone_0_1_2_7_0  1.8419999999999999
    RHS       cone_0_1_2_7_1  3.016895740563817
    RHS       cone_0_1_2_7_2  3.864577308755439
    RHS       cone_0_1_2_7_3  4.274704035489093
    RHS       cone_0_1_2_7_4  4.219326462104337
    RHS       cone_0_1_2_7_5  5.880949093264127
    RHS       cone_0_1_2_8_0  4.125693204938359
    RHS       cone_0_1_2_8_1  4.274704035489093
    RHS       cone_0_1_2_8_2  4.219326462104337
    RHS       cone_0_1_2_8_3  3.702218478711585
    RHS       cone_0_1_2_8_4  2.758620139817679
    RHS       cone_0_1_2_8_5  4.042000000000001
    RHS       cone_0_1_2_9_0  5.362859069729762
    RHS       cone_0_1_2_9_1  3.7022184787115844
    RHS       cone_0_1_2_9_2  2.7586201398176846
    RHS       cone_0_1_2_9_3  2.604599232998028
    RHS       cone_0_1_2_9_4  3.250652028520771
    RHS       cone_0_1_2_9_5  4.3409490932641255
    RHS       cone_0_1_2_10_0  5.2219999999999995
    RHS       cone_0_1_2_10_1  2.6045992329980208
    RHS       cone_0_1_2_10_2  3.2506520285207774
    RHS       cone_0_1_2_10_3  3.5009879758740503
    RHS       cone_0_1_2_10_4  3.3385470939454365
    RHS       cone_0_1_2_10_5  3.5356932049383616
    RHS       cone_0_1_2_11_0  6.90285906972976
    RHS       cone_0_1_2_11_1  3.50098797587405
    RHS       cone_0_1_2_11_2  3.33854709394544
    RHS       cone_0_1_2_11_3  2.774399460392125
    RHS       cone_0_1_2_11_5  1.8419999999999999
    RHS       cone_0_1_3_0_0  6.793051448594429
    RHS       cone_0_1_3_0_1  2.774399460392121
    RHS       cone_0_1_3_0_5  4.125693204938358
    RHS       cone_0_1_3_1_0  4.922000000000001
    RHS       cone_0_1_3_1_5  5.362859069729763
    RHS       cone_0_1_3_2_0  6.203051448594431
    RHS       cone_0_1_3_2_5  5.2219999999999995
    RHS       cone_0_1_3_3_0  5.880949093264124
    RHS       cone_0_1_3_3_5  6.902859069729762
    RHS       cone_0_1_3_4_0  4.042000000000002
    RHS       cone_0_1_3_4_5  6.79305144859443
    RHS       cone_0_1_3_5_0  4.340949093264125
    RHS       cone_0_1_3_5_3  2.6859123370709623
    RHS       cone_0_1_3_5_4  2.6148750685260516
    RHS       cone_0_1_3_5_5  4.922000000000001
    RHS       cone_0_1_3_6_0  3.53569320493836
    RHS       cone_0_1_3_6_1  2.6859123370709628
    RHS       cone_0_1_3_6_2  2.6148750685260516
    RHS       cone_0_1_3_6_3  3.0168957405638124
    RHS       cone_0_1_3_6_4  3.8645773087554436
    RHS       cone_0_1_3_6_5  6.203051448594431
    RHS       cone_0_1_3_7_0  1.8419999999999999
    RHS       cone_0_1_3_7_1  3.016895740563817
    RHS       cone_0_1_3_7_2  3.864577308755439
    RHS       cone_0_1_3_7_3  4.274704035489093
    RHS       cone_0_1_3_7_4  4.219326462104337
    RHS       cone_0_1_3_7_5  5.880949093264127
    RHS       cone_0_1_3_8_0  4.125693204938359
    RHS       cone_0_1_3_8_1  4.274704035489093
    RHS       cone_0_1_3_8_2  4.219326462104337
    RHS       cone_0_1_3_8_3  3.702218478711585
    RHS       cone_0_1_3_8_4  2.758620139817679
    RHS       cone_0_1_3_8_5  4.042000000000001
    RHS       cone_0_1_3_9_0  5.362859069729762
    RHS       cone_0_1_3_9_1  3.7022184787115844
    RHS       cone_0_1_3_9_2  2.7586201398176846
    RHS       cone_0_1_3_9_3  2.604599232998028
    RHS       cone_0_1_3_9_4  3.250652028520771
    RHS       cone_0_1_3_9_5  4.3409490932641255
    RHS       cone_0_1_3_10_0  5.2219999999999995
    RHS       cone_0_1_3_10_1  2.6045992329980208
    RHS       cone_0_1_3_10_2  3.2506520285207774
    RHS       cone_0_1_3_10_3  3.5009879758740503
    RHS       cone_0_1_3_10_4  3.3385470939454365
    RHS       cone_0_1_3_10_5  3.5356932049383616
    RHS       cone_0_1_3_11_0  6.90285906972976
    RHS       cone_0_1_3_11_1  3.50098797587405
    RHS       cone_0_1_3_11_2  3.33854709394544
    RHS       cone_0_1_3_11_3  2.774399460392125
    RHS       cone_0_1_3_11_5  1.8419999999999999
    RHS       cone_0_2_0_8_0  -0.11865979052635822
    RHS       cone_0_2_1_0_0  6.793051448594429
    RHS       cone_0_2_1_0_1  2.774399460392121
    RHS       cone_0_2_1_0_5  4.125693204938358
    RHS       cone_0_2_1_1_0  4.922000000000001
    RHS       cone_0_2_1_1_5  5.362859069729763
    RHS       cone_0_2_1_2_0  6.203051448594431
    RHS       cone_0_2_1_2_5  5.2219999999999995
    RHS       cone_0_2_1_3_0  5.880949093264124
    RHS       cone_0_2_1_3_5  6.902859069729762
    RHS       cone_0_2_1_4_0  4.042000000000002
    RHS       cone_0_2_1_4_5  6.79305144859443
    RHS       cone_0_2_1_5_0  4.340949093264125
    RHS       cone_0_2_1_5_3  2.6859123370709623
    RHS       cone_0_2_1_5_4  2.6148750685260516
    RHS       cone_0_2_1_5_5  4.922000000000001
    RHS       cone_0_2_1_6_0  3.53569320493836
    RHS       cone_0_2_1_6_1  2.6859123370709628
    RHS       cone_0_2_1_6_2  2.6148750685260516
    RHS       cone_0_2_1_6_3  3.0168957405638124
    RHS       cone_0_2_1_6_4  3.8645773087554436
    RHS       cone_0_2_1_6_5  6.203051448594431
    RHS       cone_0_2_1_7_0  1.8419999999999999
    RHS       cone_0_2_1_7_1  3.016895740563817
    RHS       cone_0_2_1_7_2  3.864577308755439
    RHS       cone_0_2_1_7_3  4.274704035489093
    RHS       cone_0_2_1_7_4  4.219326462104337
    RHS       cone_0_2_1_7_5  5.880949093264127
    RHS       cone_0_2_1_8_0  4.125693204938359
    RHS       cone_0_2_1_8_1  4.274704035489093
    RHS       cone_0_2_1_8_2  4.219326462104337
    RHS       cone_0_2_1_8_3  3.702218478711585
    RHS       cone_0_2_1_8_4  2.758620139817679
    RHS       cone_0_2_1_8_5  4.042000000000001
    RHS       cone_0_2_1_9_0  5.362859069729762
    RHS       cone_0_2_1_9_1  3.7022184787115844
    RHS       cone_0_2_1_9_2  2.7586201398176846
    RHS       cone_0_2_1_9_3  2.604599232998028
    RHS       cone_0_2_1_9_4  3.250652028520771
    RHS       cone_0_2_1_9_5  4.3409490932641255
    RHS       cone_0_2_1_10_0  5.2219999999999995
    RHS       cone_0_2_1_10_1  2.6045992329980208
    RHS       cone_0_2_1_10_2  3.2506520285207774
    RHS       cone_0_2_1_10_3  3.5009879758740503
    RHS       cone_0_2_1_10_4  3.3385470939454365
    RHS       cone_0_2_1_10_5  3.5356932049383616
    RHS       cone_0_2_1_11_0  6.90285906972976
    RHS       cone_0_2_1_11_1  3.50098797587405
    RHS       cone_0_2_1_11_2  3.33854709394544
    RHS       cone_0_2_1_11_3  2.774399460392125
    RHS       cone_0_2_1_11_5  1.8419999999999999
    RHS       cone_0_2_2_0_0  6.793051448594429
    RHS       cone_0_2_2_0_1  2.774399460392121
    RHS       cone_0_2_2_0_5  4.125693204938358
    RHS       cone_0_2_2_1_0  4.922000000000001
    RHS       cone_0_2_2_1_5  5.362859069729763
    RHS       cone_0_2_2_2_0  6.203051448594431
    RHS       cone_0_2_2_2_5  5.2219999999999995
    RHS       cone_0_2_2_3_0  5.880949093264124
    RHS       cone_0_2_2_3_5  6.902859069729762
    RHS       cone_0_2_2_4_0  4.042000000000002
    RHS       cone_0_2_2_4_5  6.79305144859443
    RHS       cone_0_2_2_5_0  4.340949093264125
    RHS       cone_0_2_2_5_3  2.6859123370709623
    RHS       cone_0_2_2_5_4  2.6148750685260516
    RHS       cone_0_2_2_5_5  4.922000000000001
    RHS       cone_0_2_2_6_0  3.53569320493836
    RHS       cone_0_2_2_6_1  2.6859123370709628
    RHS       cone_0_2_2_6_2  2.6148750685260516
    RHS       cone_0_2_2_6_3  3.0168957405638124
    RHS       cone_0_2_2_6_4  3.8645773087554436
    RHS       cone_0_2_2_6_5  6.203051448594431
    RHS       cone_0_2_2_7_0  1.8419999999999999
    RHS       cone_0_2_2_7_1  3.016895740563817
    RHS       cone_0_2_2_7_2  3.864577308755439
    RHS       cone_0_2_2_7_3  4.274704035489093
    RHS       cone_0_2_2_7_4  4.219326462104337
    RHS       cone_0_2_2_7_5  5.880949093264127
    RHS       cone_0_2_2_8_0  4.125693204938359
    RHS       cone_0_2_2_8_1  4.274704035489093
    RHS       cone_0_2_2_8_2  4.219326462104337
    RHS       cone_0_2_2_8_3  3.702218478711585
    RHS       cone_0_2_2_8_4  2.758620139817679
    RHS       cone_0_2_2_8_5  4.042000000000001
    RHS       cone_0_2_2_9_0  5.362859069729762
    RHS       cone_0_2_2_9_1  3.7022184787115844
    RHS       cone_0_2_2_9_2  2.7586201398176846
    RHS       cone_0_2_2_9_3  2.604599232998028
    RHS       cone_0_2_2_9_4  3.250652028520771
    RHS       cone_0_2_2_9_5  4.3409490932641255
    RHS       cone_0_2_2_10_0  5.2219999999999995
    RHS       cone_0_2_2_10_1  2.6045992329980208
    RHS       cone_0_2_2_10_2  3.2506520285207774
    RHS       cone_0_2_2_10_3  3.5009879758740503
    RHS       cone_0_2_2_10_4  3.3385470939454365
    RHS       cone_0_2_2_10_5  3.5356932049383616
    RHS       cone_0_2_2_11_0  6.90285906972976
    RHS       cone_0_2_2_11_1  3.50098797587405
    RHS       cone_0_2_2_11_2  3.33854709394544
    RHS       cone_0_2_2_11_3  2.774399460392125
    RHS       cone_0_2_2_11_5  1.8419999999999999
    RHS       cone_0_2_3_0_0  6.793051448594429
    RHS       cone_0_2_3_0_1  2.774399460392121
    RHS       cone_0_2_3_0_5  4.125693204938358
    RHS       cone_0_2_3_1_0  4.922000000000001
    RHS       cone_0_2_3_1_5  5.362859069729763
    RHS       cone_0_2_3_2_0  6.203051448594431
    RHS       cone_0_2_3_2_5  5.2219999999999995
    RHS       cone_0_2_3_3_0  5.880949093264124
    RHS       cone_0_2_3_3_5  6.902859069729762
    RHS       cone_0_2_3_4_0  4.042000000000002
    RHS       cone_0_2_3_4_5  6.79305144859443
    RHS       cone_0_2_3_5_0  4.340949093264125
    RHS       cone_0_2_3_5_3  2.6859123370709623
    RHS       cone_0_2_3_5_4  2.6148750685260516
    RHS       cone_0_2_3_5_5  4.922000000000001
    RHS       cone_0_2_3_6_0  3.53569320493836
    RHS       cone_0_2_3_6_1  2.6859123370709628
    RHS       cone_0_2_3_6_2  2.6148750685260516
    RHS       cone_0_2_3_6_3  3.0168957405638124
    RHS       cone_0_2_3_6_4  3.8645773087554436
    RHS       cone_0_2_3_6_5  6.203051448594431
    RHS       cone_0_2_3_7_0  1.8419999999999999
    RHS       cone_0_2_3_7_1  3.016895740563817
    RHS       cone_0_2_3_7_2  3.864577308755439
    RHS       cone_0_2_3_7_3  4.274704035489093
    RHS       cone_0_2_3_7_4  4.219326462104337
    RHS       cone_0_2_3_7_5  5.880949093264127
    RHS       cone_0_2_3_8_0  4.125693204938359
    RHS       cone_0_2_3_8_1  4.274704035489093
    RHS       cone_0_2_3_8_2  4.219326462104337
    RHS       cone_0_2_3_8_3  3.702218478711585
    RHS       cone_0_2_3_8_4  2.758620139817679
    RHS       cone_0_2_3_8_5  4.042000000000001
    RHS       cone_0_2_3_9_0  5.362859069729762
    RHS       cone_0_2_3_9_1  3.7022184787115844
    RHS       cone_0_2_3_9_2  2.7586201398176846
    RHS       cone_0_2_3_9_3  2.604599232998028
    RHS       cone_0_2_3_9_4  3.250652028520771
    RHS       cone_0_2_3_9_5  4.3409490932641255
    RHS       cone_0_2_3_10_0  5.2219999999999995
    RHS       cone_0_2_3_10_1  2.6045992329980208
    RHS       cone_0_2_3_10_2  3.2506520285207774
    RHS       cone_0_2_3_10_3  3.5009879758740503
    RHS       cone_0_2_3_10_4  3.3385470939454365
    RHS       cone_0_2_3_10_5  3.5356932049383616
    RHS       cone_0_2_3_11_0  6.90285906972976
    RHS       cone_0_2_3_11_1  3.50098797587405
    RHS       cone_0_2_3_11_2  3.33854709394544
    RHS       cone_0_2_3_11_3  2.774399460392125
    RHS       cone_0_2_3_11_5  1.8419999999999999
    RHS       cone_1_2_1_0_0  10.108744653532789
    RHS       cone_1_2_1_0_1  8.016357409309753
    RHS       cone_1_2_1_0_2  7.017911484515443
    RHS       cone_1_2_1_0_3  7.017911484515438
    RHS       cone_1_2_1_0_4  8.016357409309755
    RHS       cone_1_2_1_0_5  10.108744653532792
    RHS       cone_1_2_1_1_0  6.5440000000000005
    RHS       cone_1_2_1_1_1  7.017911484515445
    RHS       cone_1_2_1_1_2  8.016357409309753
    RHS       cone_1_2_1_1_3  8.294311539934341
    RHS       cone_1_2_1_1_4  7.83283176172805
    RHS       cone_1_2_1_1_5  11.023808162993888
    RHS       cone_1_2_1_2_0  10.108744653532789
    RHS       cone_1_2_1_2_1  8.294311539934341
    RHS       cone_1_2_1_2_2  7.832831761728054
    RHS       cone_1_2_1_2_3  6.663367158944261
    RHS       cone_1_2_1_2_4  4.865614811631035
    RHS       cone_1_2_1_2_5  9.044
    RHS       cone_1_2_1_3_0  11.023808162993888
    RHS       cone_1_2_1_3_1  6.663367158944261
    RHS       cone_1_2_1_3_2  4.865614811631037
    RHS       cone_1_2_1_3_3  4.8656148116310405
    RHS       cone_1_2_1_3_4  6.663367158944261
    RHS       cone_1_2_1_3_5  11.023808162993888
    RHS       cone_1_2_1_4_0  9.044
    RHS       cone_1_2_1_4_1  4.8656148116310485
    RHS       cone_1_2_1_4_2  6.663367158944261
    RHS       cone_1_2_1_4_3  7.832831761728055
    RHS       cone_1_2_1_4_4  8.294311539934341
    RHS       cone_1_2_1_4_5  10.108744653532792
    RHS       cone_1_2_1_5_0  11.023808162993888
    RHS       cone_1_2_1_5_1  7.832831761728057
    RHS       cone_1_2_1_5_2  8.294311539934338
    RHS       cone_1_2_1_5_3  8.016357409309755
    RHS       cone_1_2_1_5_4  7.0179114845154285
    RHS       cone_1_2_1_5_5  6.5440000000000005
    RHS       cone_1_2_1_6_0  10.108744653532792
    RHS       cone_1_2_1_6_1  8.016357409309757
    RHS       cone_1_2_1_6_2  7.017911484515432
    RHS       cone_1_2_1_6_3  7.017911484515441
    RHS       cone_1_2_1_6_4  8.016357409309757
    RHS       cone_1_2_1_6_5  10.108744653532792
    RHS       cone_1_2_1_7_0  6.5440000000000005
    RHS       cone_1_2_1_7_1  7.017911484515446
    RHS       cone_1_2_1_7_2  8.016357409309753
    RHS       cone_1_2_1_7_3  8.294311539934341
    RHS       cone_1_2_1_7_4  7.832831761728049
    RHS       cone_1_2_1_7_5  11.023808162993888
    RHS       cone_1_2_1_8_0  10.108744653532792
    RHS       cone_1_2_1_8_1  8.294311539934341
    RHS       cone_1_2_1_8_2  7.832831761728049
    RHS       cone_1_2_1_8_3  6.66336715894427
    RHS       cone_1_2_1_8_4  4.865614811631032
    RHS       cone_1_2_1_8_5  9.044
    RHS       cone_1_2_1_9_0  11.023808162993888
    RHS       cone_1_2_1_9_1  6.66336715894427
    RHS       cone_1_2_1_9_2  4.865614811631042
    RHS       cone_1_2_1_9_3  4.865614811631049
    RHS       cone_1_2_1_9_4  6.663367158944249
    RHS       cone_1_2_1_9_5  11.023808162993884
    RHS       cone_1_2_1_10_0  9.044
    RHS       cone_1_2_1_10_1  4.865614811631035
    RHS       cone_1_2_1_10_2  6.663367158944267
    RHS       cone_1_2_1_10_3  7.83283176172805
    RHS       cone_1_2_1_10_4  8.29431153993434
    RHS       cone_1_2_1_10_5  10.108744653532796
    RHS       cone_1_2_1_11_0  11.023808162993884
    RHS       cone_1_2_1_11_1  7.832831761728057
    RHS       cone_1_2_1_11_2  8.29431153993434
    RHS       cone_1_2_1_11_3  8.016357409309755
    RHS       cone_1_2_1_11_4  7.017911484515437
    RHS       cone_1_2_1_11_5  6.544
    RHS       cone_1_2_2_0_0  10.108744653532789
    RHS       cone_1_2_2_0_1  8.016357409309753
    RHS       cone_1_2_2_0_2  7.017911484515443
    RHS       cone_1_2_2_0_3  7.017911484515438
    RHS       cone_1_2_2_0_4  8.016357409309755
    RHS       cone_1_2_2_0_5  10.108744653532792
    RHS       cone_1_2_2_1_0  6.5440000000000005
    RHS       cone_1_2_2_1_1  7.017911484515445
    RHS       cone_1_2_2_1_2  8.016357409309753
    RHS       cone_1_2_2_1_3  8.294311539934341
    RHS       cone_1_2_2_1_4  7.83283176172805
    RHS       cone_1_2_2_1_5  11.023808162993888
    RHS       cone_1_2_2_2_0  10.108744653532789
    RHS       cone_1_2_2_2_1  8.294311539934341
    RHS       cone_1_2_2_2_2  7.832831761728054
    RHS       cone_1_2_2_2_3  6.663367158944261
    RHS       cone_1_2_2_2_4  4.865614811631035
    RHS       cone_1_2_2_2_5  9.044
    RHS       cone_1_2_2_3_0  11.023808162993888
    RHS       cone_1_2_2_3_1  6.663367158944261
    RHS       cone_1_2_2_3_2  4.865614811631037
    RHS       cone_1_2_2_3_3  4.8656148116310405
    RHS       cone_1_2_2_3_4  6.663367158944261
    RHS       cone_1_2_2_3_5  11.023808162993888
    RHS       cone_1_2_2_4_0  9.044
    RHS       cone_1_2_2_4_1  4.8656148116310485
    RHS       cone_1_2_2_4_2  6.663367158944261
    RHS       cone_1_2_2_4_3  7.832831761728055
    RHS       cone_1_2_2_4_4  8.294311539934341
    RHS       cone_1_2_2_4_5  10.108744653532792
    RHS       cone_1_2_2_5_0  11.023808162993888
    RHS       cone_1_2_2_5_1  7.832831761728057
    RHS       cone_1_2_2_5_2  8.294311539934338
    RHS       cone_1_2_2_5_3  8.016357409309755
    RHS       cone_1_2_2_5_4  7.0179114845154285
    RHS       cone_1_2_2_5_5  6.5440000000000005
    RHS       cone_1_2_2_6_0  10.108744653532792
    RHS       cone_1_2_2_6_1  8.016357409309757
    RHS       cone_1_2_2_6_2  7.017911484515432
    RHS       cone_1_2_2_6_3  7.017911484515441
    RHS       cone_1_2_2_6_4  8.016357409309757
    RHS       cone_1_2_2_6_5  10.108744653532792
    RHS       cone_1_2_2_7_0  6.5440000000000005
    RHS       cone_1_2_2_7_1  7.017911484515446
    RHS       cone_1_2_2_7_2  8.016357409309753
    RHS       cone_1_2_2_7_3  8.294311539934341
    RHS       cone_1_2_2_7_4  7.832831761728049
    RHS       cone_1_2_2_7_5  11.023808162993888
    RHS       cone_1_2_2_8_0  10.108744653532792
    RHS       cone_1_2_2_8_1  8.294311539934341
    RHS       cone_1_2_2_8_2  7.832831761728049
    RHS       cone_1_2_2_8_3  6.66336715894427
    RHS       cone_1_2_2_8_4  4.865614811631032
    RHS       cone_1_2_2_8_5  9.044
    RHS       cone_1_2_2_9_0  11.023808162993888
    RHS       cone_1_2_2_9_1  6.66336715894427
    RHS       cone_1_2_2_9_2  4.865614811631042
    RHS       cone_1_2_2_9_3  4.865614811631049
    RHS       cone_1_2_2_9_4  6.663367158944249
    RHS       cone_1_2_2_9_5  11.023808162993884
    RHS       cone_1_2_2_10_0  9.044
    RHS       cone_1_2_2_10_1  4.865614811631035
    RHS       cone_1_2_2_10_2  6.663367158944267
    RHS       cone_1_2_2_10_3  7.83283176172805
    RHS       cone_1_2_2_10_4  8.29431153993434
    RHS       cone_1_2_2_10_5  10.108744653532796
    RHS       cone_1_2_2_11_0  11.023808162993884
    RHS       cone_1_2_2_11_1  7.832831761728057
    RHS       cone_1_2_2_11_2  8.29431153993434
    RHS       cone_1_2_2_11_3  8.016357409309755
    RHS       cone_1_2_2_11_4  7.017911484515437
    RHS       cone_1_2_2_11_5  6.544
    RHS       cone_1_2_3_0_0  10.108744653532789
    RHS       cone_1_2_3_0_1  8.016357409309753
    RHS       cone_1_2_3_0_2  7.017911484515443
    RHS       cone_1_2_3_0_3  7.017911484515438
    RHS       cone_1_2_3_0_4  8.016357409309755
    RHS       cone_1_2_3_0_5  10.108744653532792
    RHS       cone_1_2_3_1_0  6.5440000000000005
    RHS       cone_1_2_3_1_1  7.017911484515445
    RHS       cone_1_2_3_1_2  8.016357409309753
    RHS       cone_1_2_3_1_3  8.294311539934341
    RHS       cone_1_2_3_1_4  7.83283176172805
    RHS       cone_1_2_3_1_5  11.023808162993888
    RHS       cone_1_2_3_2_0  10.108744653532789
    RHS       cone_1_2_3_2_1  8.294311539934341
    RHS       cone_1_2_3_2_2  7.832831761728054
    RHS       cone_1_2_3_2_3  6.663367158944261
    RHS       cone_1_2_3_2_4  4.865614811631035
    RHS       cone_1_2_3_2_5  9.044
    RHS       cone_1_2_3_3_0  11.023808162993888
    RHS       cone_1_2_3_3_1  6.663367158944261
    RHS       cone_1_2_3_3_2  4.865614811631037
    RHS       cone_1_2_3_3_3  4.8656148116310405
    RHS       cone_1_2_3_3_4  6.663367158944261
    RHS       cone_1_2_3_3_5  11.023808162993888
    RHS       cone_1_2_3_4_0  9.044
    RHS       cone_1_2_3_4_1  4.8656148116310485
    RHS       cone_1_2_3_4_2  6.663367158944261
    RHS       cone_1_2_3_4_3  7.832831761728055
    RHS       cone_1_2_3_4_4  8.294311539934341
    RHS       cone_1_2_3_4_5  10.108744653532792
    RHS       cone_1_2_3_5_0  11.023808162993888
    RHS       cone_1_2_3_5_1  7.832831761728057
    RHS       cone_1_2_3_5_2  8.294311539934338
    RHS       cone_1_2_3_5_3  8.016357409309755
    RHS       cone_1_2_3_5_4  7.0179114845154285
    RHS       cone_1_2_3_5_5  6.5440000000000005
    RHS       cone_1_2_3_6_0  10.108744653532792
    RHS       cone_1_2_3_6_1  8.016357409309757
    RHS       cone_1_2_3_6_2  7.017911484515432
    RHS       cone_1_2_3_6_3  7.017911484515441
    RHS       cone_1_2_3_6_4  8.016357409309757
    RHS       cone_1_2_3_6_5  10.108744653532792
    RHS       cone_1_2_3_7_0  6.5440000000000005
    RHS       cone_1_2_3_7_1  7.017911484515446
    RHS       cone_1_2_3_7_2  8.016357409309753
    RHS       cone_1_2_3_7_3  8.294311539934341
    RHS       cone_1_2_3_7_4  7.832831761728049
    RHS       cone_1_2_3_7_5  11.023808162993888
    RHS       cone_1_2_3_8_0  10.108744653532792
    RHS       cone_1_2_3_8_1  8.294311539934341
    RHS       cone_1_2_3_8_2  7.832831761728049
    RHS       cone_1_2_3_8_3  6.66336715894427
    RHS       cone_1_2_3_8_4  4.865614811631032
    RHS       cone_1_2_3_8_5  9.044
    RHS       cone_1_2_3_9_0  11.023808162993888
    RHS       cone_1_2_3_9_1  6.66336715894427
    RHS       cone_1_2_3_9_2  4.865614811631042
    RHS       cone_1_2_3_9_3  4.865614811631049
    RHS       cone_1_2_3_9_4  6.663367158944249
    RHS       cone_1_2_3_9_5  11.023808162993884
    RHS       cone_1_2_3_10_0  9.044
    RHS       cone_1_2_3_10_1  4.865614811631035
    RHS       cone_1_2_3_10_2  6.663367158944267
    RHS       cone_1_2_3_10_3  7.83283176172805
    RHS       cone_1_2_3_10_4  8.29431153993434
    RHS       cone_1_2_3_10_5  10.108744653532796
    RHS       cone_1_2_3_11_0  11.023808162993884
    RHS       cone_1_2_3_11_1  7.832831761728057
    RHS       cone_1_2_3_11_2  8.29431153993434
    RHS       cone_1_2_3_11_3  8.016357409309755
    RHS       cone_1_2_3_11_4  7.017911484515437
    RHS       cone_1_2_3_11_5  6.544
    RHS       cone_dt_1_2_0_6_5  0.060600007505598186
    RHS       cone_dt_1_2_1_0_0  10.79032142003052
    RHS       cone_dt_1_2_1_0_1  8.658688966128166
    RHS       cone_dt_1_2_1_0_2  7.538412379887388
    RHS       cone_dt_1_2_1_0_3  7.53841237988739
    RHS       cone_dt_1_2_1_0_4  8.658688966128164
    RHS       cone_dt_1_2_1_0_5  10.79032142003052
    RHS       cone_dt_1_2_1_1_0  6.984
    RHS       cone_dt_1_2_1_1_1  7.538412379887388
    RHS       cone_dt_1_2_1_1_2  8.658688966128166
    RHS       cone_dt_1_2_1_1_3  8.999707287672313
    RHS       cone_dt_1_2_1_1_4  8.538227509466026
    RHS       cone_dt_1_2_1_1_5  11.705384929491617
    RHS       cone_dt_1_2_1_2_0  10.79032142003052
    RHS       cone_dt_1_2_1_2_1  8.999707287672313
    RHS       cone_dt_1_2_1_2_2  8.538227509466026
    RHS       cone_dt_1_2_1_2_3  7.30569871576267
    RHS       cone_dt_1_2_1_2_4  5.386115707002997
    RHS       cone_dt_1_2_1_2_5  9.484000000000002
    RHS       cone_dt_1_2_1_3_0  11.705384929491615
    RHS       cone_dt_1_2_1_3_1  7.305698715762672
    RHS       cone_dt_1_2_1_3_2  5.3861157070029915
    RHS       cone_dt_1_2_1_3_3  5.38611570700299
    RHS       cone_dt_1_2_1_3_4  7.305698715762675
    RHS       cone_dt_1_2_1_3_5  11.705384929491617
    RHS       cone_dt_1_2_1_4_0  9.484000000000002
    RHS       cone_dt_1_2_1_4_1  5.3861157070029915
    RHS       cone_dt_1_2_1_4_2  7.30569871576267
    RHS       cone_dt_1_2_1_4_3  8.538227509466022
    RHS       cone_dt_1_2_1_4_4  8.99970728767231
    RHS       cone_dt_1_2_1_4_5  10.790321420030521
    RHS       cone_dt_1_2_1_5_0  11.705384929491617
    RHS       cone_dt_1_2_1_5_1  8.538227509466026
    RHS       cone_dt_1_2_1_5_2  8.99970728767231
    RHS       cone_dt_1_2_1_5_3  8.658688966128164
    RHS       cone_dt_1_2_1_5_4  7.538412379887392
    RHS       cone_dt_1_2_1_5_5  6.984
    RHS       cone_dt_1_2_1_6_0  10.79032142003052
    RHS       cone_dt_1_2_1_6_1  8.658688966128164
    RHS       cone_dt_1_2_1_6_2  7.538412379887392
    RHS       cone_dt_1_2_1_6_3  7.53841237988739
    RHS       cone_dt_1_2_1_6_4  8.658688966128166
    RHS       cone_dt_1_2_1_6_5  10.79032142003052
    RHS       cone_dt_1_2_1_7_0  6.984000000000001
    RHS       cone_dt_1_2_1_7_1  7.53841237988739
    RHS       cone_dt_1_2_1_7_2  8.658688966128166
    RHS       cone_dt_1_2_1_7_3  8.999707287672312
    RHS       cone_dt_1_2_1_7_4  8.538227509466024
    RHS       cone_dt_1_2_1_7_5  11.705384929491618
    RHS       cone_dt_1_2_1_8_0  10.790321420030516
    RHS       cone_dt_1_2_1_8_1  8.999707287672312
    RHS       cone_dt_1_2_1_8_2  8.538227509466024
    RHS       cone_dt_1_2_1_8_3  7.30569871576267
    RHS       cone_dt_1_2_1_8_4  5.386115707002993
    RHS       cone_dt_1_2_1_8_5  9.484000000000002
    RHS       cone_dt_1_2_1_9_0  11.705384929491617
    RHS       cone_dt_1_2_1_9_1  7.305698715762672
    RHS       cone_dt_1_2_1_9_2  5.386115707002999
    RHS       cone_dt_1_2_1_9_3  5.3861157070029915
    RHS       cone_dt_1_2_1_9_4  7.305698715762663
    RHS       cone_dt_1_2_1_9_5  11.705384929491615
    RHS       cone_dt_1_2_1_10_0  9.484000000000002
    RHS       cone_dt_1_2_1_10_1  5.3861157070029915
    RHS       cone_dt_1_2_1_10_2  7.3056987157626665
    RHS       cone_dt_1_2_1_10_3  8.538227509466024
    RHS       cone_dt_1_2_1_10_4  8.99970728767231
    RHS       cone_dt_1_2_1_10_5  10.790321420030521
    RHS       cone_dt_1_2_1_11_0  11.705384929491615
    RHS       cone_dt_1_2_1_11_1  8.53822750946602
    RHS       cone_dt_1_2_1_11_2  8.999707287672308
    RHS       cone_dt_1_2_1_11_3  8.658688966128166
    RHS       cone_dt_1_2_1_11_4  7.538412379887395
    RHS       cone_dt_1_2_1_11_5  6.984000000000001
    RHS       cone_dt_1_2_2_0_0  10.79032142003052
    RHS       cone_dt_1_2_2_0_1  8.658688966128166
    RHS       cone_dt_1_2_2_0_2  7.538412379887388
    RHS       cone_dt_1_2_2_0_3  7.53841237988739
    RHS       cone_dt_1_2_2_0_4  8.658688966128164
    RHS       cone_dt_1_2_2_0_5  10.79032142003052
    RHS       cone_dt_1_2_2_1_0  6.984
    RHS       cone_dt_1_2_2_1_1  7.538412379887388
    RHS       cone_dt_1_2_2_1_2  8.658688966128166
    RHS       cone_dt_1_2_2_1_3  8.999707287672313
    RHS       cone_dt_1_2_2_1_4  8.538227509466026
    RHS       cone_dt_1_2_2_1_5  11.705384929491617
    RHS       cone_dt_1_2_2_2_0  10.79032142003052
    RHS       cone_dt_1_2_2_2_1  8.999707287672313
    RHS       cone_dt_1_2_2_2_2  8.538227509466026
    RHS       cone_dt_1_2_2_2_3  7.30569871576267
    RHS       cone_dt_1_2_2_2_4  5.386115707002997
    RHS       cone_dt_1_2_2_2_5  9.484000000000002
    RHS       cone_dt_1_2_2_3_0  11.705384929491615
    RHS       cone_dt_1_2_2_3_1  7.305698715762672
    RHS       cone_dt_1_2_2_3_2  5.3861157070029915
    RHS       cone_dt_1_2_2_3_3  5.38611570700299
    RHS       cone_dt_1_2_2_3_4  7.305698715762675
    RHS       cone_dt_1_2_2_3_5  11.705384929491617
    RHS       cone_dt_1_2_2_4_0  9.484000000000002
    RHS       cone_dt_1_2_2_4_1  5.3861157070029915
    RHS       cone_dt_1_2_2_4_2  7.30569871576267
    RHS       cone_dt_1_2_2_4_3  8.538227509466022
    RHS       cone_dt_1_2_2_4_4  8.99970728767231
    RHS       cone_dt_1_2_2_4_5  10.790321420030521
    RHS       cone_dt_1_2_2_5_0  11.705384929491617
    RHS       cone_dt_1_2_2_5_1  8.538227509466026
    RHS       cone_dt_1_2_2_5_2  8.99970728767231
    RHS       cone_dt_1_2_2_5_3  8.658688966128164
    RHS       cone_dt_1_2_2_5_4  7.538412379887392
    RHS       cone_dt_1_2_2_5_5  6.984
    RHS       cone_dt_1_2_2_6_0  10.79032142003052
    RHS       cone_dt_1_2_2_6_1  8.658688966128164
    RHS       cone_dt_1_2_2_6_2  7.538412379887392
    RHS       cone_dt_1_2_2_6_3  7.53841237988739
    RHS       cone_dt_1_2_2_6_4  8.658688966128166
    RHS       cone_dt_1_2_2_6_5  10.79032142003052
    RHS       cone_dt_1_2_2_7_0  6.984000000000001
    RHS       cone_dt_1_2_2_7_1  7.53841237988739
    RHS       cone_dt_1_2_2_7_2  8.658688966128166
    RHS       cone_dt_1_2_2_7_3  8.999707287672312
    RHS       cone_dt_1_2_2_7_4  8.538227509466024
    RHS       cone_dt_1_2_2_7_5  11.705384929491618
    RHS       cone_dt_1_2_2_8_0  10.790321420030516
    RHS       cone_dt_1_2_2_8_1  8.999707287672312
    RHS       cone_dt_1_2_2_8_2  8.538227509466024
    RHS       cone_dt_1_2_2_8_3  7.30569871576267
    RHS       cone_dt_1_2_2_8_4  5.386115707002993
    RHS       cone_dt_1_2_2_8_5  9.484000000000002
    RHS       cone_dt_1_2_2_9_0  11.705384929491617
    RHS       cone_dt_1_2_2_9_1  7.305698715762672
    RHS       cone_dt_1_2_2_9_2  5.386115707002999
    RHS       cone_dt_1_2_2_9_3  5.3861157070029915
    RHS       cone_dt_1_2_2_9_4  7.305698715762663
    RHS       cone_dt_1_2_2_9_5  11.705384929491615
    RHS       cone_dt_1_2_2_10_0  9.484000000000002
    RHS       cone_dt_1_2_2_10_1  5.3861157070029915
    RHS       cone_dt_1_2_2_10_2  7.3056987157626665
    RHS       cone_dt_1_2_2_10_3  8.538227509466024
    RHS       cone_dt_1_2_2_10_4  8.99970728767231
    RHS       cone_dt_1_2_2_10_5  10.790321420030521
    RHS       cone_dt_1_2_2_11_0  11.705384929491615
    RHS       cone_dt_1_2_2_11_1  8.53822750946602
    RHS       cone_dt_1_2_2_11_2  8.999707287672308
    RHS       cone_dt_1_2_2_11_3  8.658688966128166
    RHS       cone_dt_1_2_2_11_4  7.538412379887395
    RHS       cone_dt_1_2_2_11_5  6.984000000000001
    RHS       los_0_1_0_1_6_1  4.581
    RHS       los_dt_0_1_0_1_6_1  4.746
    RHS       los_0_1_0_1_7_1  5.632762374736513
    RHS       los_dt_0_1_0_1_7_1  5.858156566360946
    RHS       los_0_1_0_1_8_1  5.175230620005967
    RHS       los_dt_0_1_0_1_8_1  5.400624811630399
    RHS       los_0_1_0_2_6_1  4.581
    RHS       los_dt_0_1_0_2_6_1  4.746
    RHS       los_0_1_0_2_7_1  5.632762374736513
    RHS       los_dt_0_1_0_2_7_1  5.858156566360946
    RHS       los_0_1_0_2_8_1  5.175230620005967
    RHS       los_dt_0_1_0_2_8_1  5.400624811630399
    RHS       los_0_1_0_3_6_1  4.581
    RHS       los_0_1_0_3_7_1  5.632762374736513
    RHS       los_0_1_0_3_8_1  5.175230620005967
    RHS       los_0_2_0_1_6_1  4.581
    RHS       los_dt_0_2_0_1_6_1  4.746
    RHS       los_0_2_0_1_7_1  5.632762374736513
    RHS       los_dt_0_2_0_1_7_1  5.858156566360946
    RHS       los_0_2_0_1_8_1  5.175230620005967
    RHS       los_dt_0_2_0_1_8_1  5.400624811630399
    RHS       los_0_2_0_2_6_1  4.581
    RHS       los_dt_0_2_0_2_6_1  4.746
    RHS       los_0_2_0_2_7_1  5.632762374736513
    RHS       los_dt_0_2_0_2_7_1  5.858156566360946
    RHS       los_0_2_0_2_8_1  5.175230620005967
    RHS       los_dt_0_2_0_2_8_1  5.400624811630399
    RHS       los_0_2_0_3_6_1  4.581
    RHS       los_0_2_0_3_7_1  5.632762374736513
    RHS       los_0_2_0_3_8_1  5.175230620005967
    RHS       los_1_2_0_1_0_0  -0.16900000000000004
    RHS       los_1_2_0_1_0_1  -0.16900000000000004
    RHS       los_dt_1_2_0_1_0_0  -0.0040000000000000036
    RHS       los_dt_1_2_0_1_0_1  -0.0040000000000000036
    RHS       los_1_2_0_1_1_0  -0.23085829323956997
    RHS       los_1_2_0_1_1_1  -0.23085829323956997
    RHS       los_dt_1_2_0_1_1_0  -0.005464101615137551
    RHS       los_dt_1_2_0_1_1_1  -0.005464101615137551
    RHS       los_1_2_0_1_2_0  -0.23085829323956997
    RHS       los_1_2_0_1_2_1  -0.23085829323956997
    RHS       los_dt_1_2_0_1_2_0  -0.005464101615137551
    RHS       los_dt_1_2_0_1_2_1  -0.005464101615137551
    RHS       los_1_2_0_1_4_0  2.144141706760429
    RHS       los_1_2_0_1_4_1  2.144141706760429
    RHS       los_dt_1_2_0_1_4_0  2.3695358983848616
    RHS       los_dt_1_2_0_1_4_1  2.3695358983848616
    RHS       los_1_2_0_1_5_0  3.8827623747365143
    RHS       los_1_2_0_1_5_1  3.8827623747365143
    RHS       los_dt_1_2_0_1_5_0  4.108156566360946
    RHS       los_dt_1_2_0_1_5_1  4.108156566360946
    RHS       los_1_2_0_1_6_0  4.581
    RHS       los_1_2_0_1_6_1  4.581
    RHS       los_dt_1_2_0_1_6_0  4.746
    RHS       los_dt_1_2_0_1_6_1  4.746
    RHS       los_1_2_0_1_7_0  5.632762374736513
    RHS       los_1_2_0_1_7_1  5.632762374736513
    RHS       los_dt_1_2_0_1_7_0  5.858156566360946
    RHS       los_dt_1_2_0_1_7_1  5.858156566360946
    RHS       los_1_2_0_1_8_0  5.175230620005967
    RHS       los_1_2_0_1_8_1  5.175230620005967
    RHS       los_dt_1_2_0_1_8_0  5.400624811630399
    RHS       los_dt_1_2_0_1_8_1  5.400624811630399
    RHS       los_1_2_0_1_9_0  3.331
    RHS       los_1_2_0_1_9_1  3.331
    RHS       los_dt_1_2_0_1_9_0  3.496
    RHS       los_dt_1_2_0_1_9_1  3.496
    RHS       los_1_2_0_1_10_0  2.8002306200059652
    RHS       los_1_2_0_1_10_1  2.8002306200059652
    RHS       los_dt_1_2_0_1_10_0  3.0256248116303976
    RHS       los_dt_1_2_0_1_10_1  3.0256248116303976
    RHS       los_1_2_0_1_11_0  1.5191417067604311
    RHS       los_1_2_0_1_11_1  1.5191417067604311
    RHS       los_dt_1_2_0_1_11_0  1.7445358983848636
    RHS       los_dt_1_2_0_1_11_1  1.7445358983848636
    RHS       los_1_2_0_2_0_0  -0.16900000000000004
    RHS       los_1_2_0_2_0_1  -0.16900000000000004
    RHS       los_dt_1_2_0_2_0_0  -0.0040000000000000036
    RHS       los_dt_1_2_0_2_0_1  -0.0040000000000000036
    RHS       los_1_2_0_2_1_0  -0.23085829323956997
    RHS       los_1_2_0_2_1_1  -0.23085829323956997
    RHS       los_dt_1_2_0_2_1_0  -0.005464101615137551
    RHS       los_dt_1_2_0_2_1_1  -0.005464101615137551
    RHS       los_1_2_0_2_2_0  -0.23085829323956997
    RHS       los_1_2_0_2_2_1  -0.23085829323956997
    RHS       los_dt_1_2_0_2_2_0  -0.005464101615137551
    RHS       los_dt_1_2_0_2_2_1  -0.005464101615137551
    RHS       los_1_2_0_2_4_0  2.144141706760429
    RHS       los_1_2_0_2_4_1  2.144141706760429
    RHS       los_dt_1_2_0_2_4_0  2.3695358983848616
    RHS       los_dt_1_2_0_2_4_1  2.3695358983848616
    RHS       los_1_2_0_2_5_0  3.8827623747365143
    RHS       los_1_2_0_2_5_1  3.8827623747365143
    RHS       los_dt_1_2_0_2_5_0  4.108156566360946
    RHS       los_dt_1_2_0_2_5_1  4.108156566360946
    RHS       los_1_2_0_2_6_0  4.581
    RHS       los_1_2_0_2_6_1  4.581
    RHS       los_dt_1_2_0_2_6_0  4.746
    RHS       los_dt_1_2_0_2_6_1  4.746
    RHS       los_1_2_0_2_7_0  5.632762374736513
    RHS       los_1_2_0_2_7_1  5.632762374736513
    RHS       los_dt_1_2_0_2_7_0  5.858156566360946
    RHS       los_dt_1_2_0_2_7_1  5.858156566360946
    RHS       los_1_2_0_2_8_0  5.175230620005967
    RHS       los_1_2_0_2_8_1  5.175230620005967
    RHS       los_dt_1_2_0_2_8_0  5.400624811630399
    RHS       los_dt_1_2_0_2_8_1  5.400624811630399
    RHS       los_1_2_0_2_9_0  3.331
    RHS       los_1_2_0_2_9_1  3.331
    RHS       los_dt_1_2_0_2_9_0  3.496
    RHS       los_dt_1_2_0_2_9_1  3.496
    RHS       los_1_2_0_2_10_0  2.8002306200059652
    RHS       los_1_2_0_2_10_1  2.8002306200059652
    RHS       los_dt_1_2_0_2_10_0  3.0256248116303976
    RHS       los_dt_1_2_0_2_10_1  3.0256248116303976
    RHS       los_1_2_0_2_11_0  1.5191417067604311
    RHS       los_1_2_0_2_11_1  1.5191417067604311
    RHS       los_dt_1_2_0_2_11_0  1.7445358983848636
    RHS       los_dt_1_2_0_2_11_1  1.7445358983848636
    RHS       los_1_2_0_3_0_0  -0.16900000000000004
    RHS       los_1_2_0_3_0_1  -0.16900000000000004
    RHS       los_1_2_0_3_1_0  -0.23085829323956997
    RHS       los_1_2_0_3_1_1  -0.23085829323956997
    RHS       los_1_2_0_3_2_0  -0.23085829323956997
    RHS       los_1_2_0_3_2_1  -0.23085829323956997
    RHS       los_1_2_0_3_4_0  2.144141706760429
    RHS       los_1_2_0_3_4_1  2.144141706760429
    RHS       los_1_2_0_3_5_0  3.8827623747365143
    RHS       los_1_2_0_3_5_1  3.8827623747365143
    RHS       los_1_2_0_3_6_0  4.581
    RHS       los_1_2_0_3_6_1  4.581
    RHS       los_1_2_0_3_7_0  5.632762374736513
    RHS       los_1_2_0_3_7_1  5.632762374736513
    RHS       los_1_2_0_3_8_0  5.175230620005967
    RHS       los_1_2_0_3_8_1  5.175230620005967
    RHS       los_1_2_0_3_9_0  3.331
    RHS       los_1_2_0_3_9_1  3.331
    RHS       los_1_2_0_3_10_0  2.8002306200059652
    RHS       los_1_2_0_3_10_1  2.8002306200059652
    RHS       los_1_2_0_3_11_0  1.5191417067604311
    RHS       los_1_2_0_3_11_1  1.5191417067604311
    RHS       los_0_1_1_1_0_1  -0.16900000000000004
    RHS       los_dt_0_1_1_1_0_1  -0.0040000000000000036
    RHS       los_0_1_1_1_1_1  -0.23085829323956997
    RHS       los_dt_0_1_1_1_1_1  -0.005464101615137773
    RHS       los_0_1_1_1_2_1  -0.2308582932395702
    RHS       los_dt_0_1_1_1_2_1  -0.005464101615137773
    RHS       los_0_1_1_1_3_1  -0.16900000000000004
    RHS       los_dt_0_1_1_1_3_1  -0.0040000000000000036
    RHS       los_0_1_1_1_4_1  2.144141706760429
    RHS       los_dt_0_1_1_1_4_1  2.3695358983848616
    RHS       los_0_1_1_1_11_1  1.5191417067604314
    RHS       los_dt_0_1_1_1_11_1  1.7445358983848638
    RHS       los_0_1_1_2_0_1  -0.16900000000000004
    RHS       los_dt_0_1_1_2_0_1  -0.0040000000000000036
    RHS       los_0_1_1_2_1_1  -0.23085829323956997
    RHS       los_dt_0_1_1_2_1_1  -0.005464101615137773
    RHS       los_0_1_1_2_2_1  -0.2308582932395702
    RHS       los_dt_0_1_1_2_2_1  -0.005464101615137773
    RHS       los_0_1_1_2_3_1  -0.16900000000000004
    RHS       los_dt_0_1_1_2_3_1  -0.0040000000000000036
    RHS       los_0_1_1_2_4_1  2.144141706760429
    RHS       los_dt_0_1_1_2_4_1  2.3695358983848616
    RHS       los_0_1_1_2_11_1  1.5191417067604314
    RHS       los_dt_0_1_1_2_11_1  1.7445358983848638
    RHS       los_0_1_1_3_0_1  -0.16900000000000004
    RHS       los_0_1_1_3_1_1  -0.23085829323956997
    RHS       los_0_1_1_3_2_1  -0.2308582932395702
    RHS       los_0_1_1_3_3_1  -0.16900000000000004
    RHS       los_0_1_1_3_4_1  2.144141706760429
    RHS       los_0_1_1_3_11_1  1.5191417067604314
    RHS       los_0_2_1_1_0_1  -0.16900000000000004
    RHS       los_dt_0_2_1_1_0_1  -0.0040000000000000036
    RHS       los_0_2_1_1_1_1  -0.23085829323956997
    RHS       los_dt_0_2_1_1_1_1  -0.005464101615137773
    RHS       los_0_2_1_1_2_1  -0.2308582932395702
    RHS       los_dt_0_2_1_1_2_1  -0.005464101615137773
    RHS       los_0_2_1_1_3_1  -0.16900000000000004
    RHS       los_dt_0_2_1_1_3_1  -0.0040000000000000036
    RHS       los_0_2_1_1_4_1  2.144141706760429
    RHS       los_dt_0_2_1_1_4_1  2.3695358983848616
    RHS       los_0_2_1_1_11_1  1.5191417067604314
    RHS       los_dt_0_2_1_1_11_1  1.7445358983848638
    RHS       los_0_2_1_2_0_1  -0.16900000000000004
    RHS       los_dt_0_2_1_2_0_1  -0.0040000000000000036
    RHS       los_0_2_1_2_1_1  -0.23085829323956997
    RHS       los_dt_0_2_1_2_1_1  -0.005464101615137773
    RHS       los_0_2_1_2_2_1  -0.2308582932395702
    RHS       los_dt_0_2_1_2_2_1  -0.005464101615137773
    RHS       los_0_2_1_2_3_1  -0.16900000000000004
    RHS       los_dt_0_2_1_2_3_1  -0.0040000000000000036
    RHS       los_0_2_1_2_4_1  2.144141706760429
    RHS       los_dt_0_2_1_2_4_1  2.3695358983848616
    RHS       los_0_2_1_2_11_1  1.5191417067604314
    RHS       los_dt_0_2_1_2_11_1  1.7445358983848638
    RHS       los_0_2_1_3_0_1  -0.16900000000000004
    RHS       los_0_2_1_3_1_1  -0.23085829323956997
    RHS       los_0_2_1_3_2_1  -0.2308582932395702
    RHS       los_0_2_1_3_3_1  -0.16900000000000004
    RHS       los_0_2_1_3_4_1  2.144141706760429
    RHS       los_0_2_1_3_11_1  1.5191417067604314
    RHS       los_1_2_1_1_0_0  -0.16900000000000004
    RHS       los_1_2_1_1_0_1  -0.16900000000000004
    RHS       los_dt_1_2_1_1_0_0  -0.0040000000000000036
    RHS       los_dt_1_2_1_1_0_1  -0.0040000000000000036
    RHS       los_1_2_1_1_1_0  -0.23085829323956997
    RHS       los_1_2_1_1_1_1  -0.23085829323956997
    RHS       los_dt_1_2_1_1_1_0  -0.005464101615137773
    RHS       los_dt_1_2_1_1_1_1  -0.005464101615137773
    RHS       los_1_2_1_1_2_0  -0.2308582932395702
    RHS       los_1_2_1_1_2_1  -0.2308582932395702
    RHS       los_dt_1_2_1_1_2_0  -0.005464101615137773
    RHS       los_dt_1_2_1_1_2_1  -0.005464101615137773
    RHS       los_1_2_1_1_3_0  -0.16900000000000004
    RHS       los_1_2_1_1_3_1  -0.16900000000000004
    RHS       los_dt_1_2_1_1_3_0  -0.0040000000000000036
    RHS       los_dt_1_2_1_1_3_1  -0.0040000000000000036
    RHS       los_1_2_1_1_4_0  2.144141706760429
    RHS       los_1_2_1_1_4_1  2.144141706760429
    RHS       los_dt_1_2_1_1_4_0  2.3695358983848616
    RHS       los_dt_1_2_1_1_4_1  2.3695358983848616
    RHS       los_1_2_1_1_5_0  3.8827623747365143
    RHS       los_1_2_1_1_5_1  3.8827623747365143
    RHS       los_dt_1_2_1_1_5_0  4.108156566360946
    RHS       los_dt_1_2_1_1_5_1  4.108156566360946
    RHS       los_1_2_1_1_6_0  4.581
    RHS       los_1_2_1_1_6_1  4.581
    RHS       los_dt_1_2_1_1_6_0  4.746
    RHS       los_dt_1_2_1_1_6_1  4.746
    RHS       los_1_2_1_1_7_0  5.632762374736513
    RHS       los_1_2_1_1_7_1  5.632762374736513
    RHS       los_dt_1_2_1_1_7_0  5.858156566360946
    RHS       los_dt_1_2_1_1_7_1  5.858156566360946
    RHS       los_1_2_1_1_8_0  5.175230620005967
    RHS       los_1_2_1_1_8_1  5.175230620005967
    RHS       los_dt_1_2_1_1_8_0  5.400624811630399
    RHS       los_dt_1_2_1_1_8_1  5.400624811630399
    RHS       los_1_2_1_1_9_0  3.331
    RHS       los_1_2_1_1_9_1  3.331
    RHS       los_dt_1_2_1_1_9_0  3.496
    RHS       los_dt_1_2_1_1_9_1  3.496
    RHS       los_1_2_1_1_10_0  2.8002306200059652
    RHS       los_1_2_1_1_10_1  2.8002306200059652
    RHS       los_dt_1_2_1_1_10_0  3.0256248116303976
    RHS       los_dt_1_2_1_1_10_1  3.0256248116303976
    RHS       los_1_2_1_1_11_0  1.5191417067604314
    RHS       los_1_2_1_1_11_1  1.5191417067604314
    RHS       los_dt_1_2_1_1_11_0  1.7445358983848638
    RHS       los_dt_1_2_1_1_11_1  1.7445358983848638
    RHS       los_1_2_1_2_0_0  -0.16900000000000004
    RHS       los_1_2_1_2_0_1  -0.16900000000000004
    RHS       los_dt_1_2_1_2_0_0  -0.0040000000000000036
    RHS       los_dt_1_2_1_2_0_1  -0.0040000000000000036
    RHS       los_1_2_1_2_1_0  -0.23085829323956997
    RHS       los_1_2_1_2_1_1  -0.23085829323956997
    RHS       los_dt_1_2_1_2_1_0  -0.005464101615137773
    RHS       los_dt_1_2_1_2_1_1  -0.005464101615137773
    RHS       los_1_2_1_2_2_0  -0.2308582932395702
    RHS       los_1_2_1_2_2_1  -0.2308582932395702
    RHS       los_dt_1_2_1_2_2_0  -0.005464101615137773
    RHS       los_dt_1_2_1_2_2_1  -0.005464101615137773
    RHS       los_1_2_1_2_3_0  -0.16900000000000004
    RHS       los_1_2_1_2_3_1  -0.16900000000000004
    RHS       los_dt_1_2_1_2_3_0  -0.0040000000000000036
    RHS       los_dt_1_2_1_2_3_1  -0.0040000000000000036
    RHS       los_1_2_1_2_4_0  2.144141706760429
    RHS       los_1_2_1_2_4_1  2.144141706760429
    RHS       los_dt_1_2_1_2_4_0  2.3695358983848616
    RHS       los_dt_1_2_1_2_4_1  2.3695358983848616
    RHS       los_1_2_1_2_5_0  3.8827623747365143
    RHS       los_1_2_1_2_5_1  3.8827623747365143
    RHS       los_dt_1_2_1_2_5_0  4.108156566360946
    RHS       los_dt_1_2_1_2_5_1  4.108156566360946
    RHS       los_1_2_1_2_6_0  4.581
    RHS       los_1_2_1_2_6_1  4.581
    RHS       los_dt_1_2_1_2_6_0  4.746
    RHS       los_dt_1_2_1_2_6_1  4.746
    RHS       los_1_2_1_2_7_0  5.632762374736513
    RHS       los_1_2_1_2_7_1  5.632762374736513
    RHS       los_dt_1_2_1_2_7_0  5.858156566360946
    RHS       los_dt_1_2_1_2_7_1  5.858156566360946
    RHS       los_1_2_1_2_8_0  5.175230620005967
    RHS       los_1_2_1_2_8_1  5.175230620005967
    RHS       los_dt_1_2_1_2_8_0  5.400624811630399
    RHS       los_dt_1_2_1_2_8_1  5.400624811630399
    RHS       los_1_2_1_2_9_0  3.331
    RHS       los_1_2_1_2_9_1  3.331
    RHS       los_dt_1_2_1_2_9_0  3.496
    RHS       los_dt_1_2_1_2_9_1  3.496
    RHS       los_1_2_1_2_10_0  2.8002306200059652
    RHS       los_1_2_1_2_10_1  2.8002306200059652
    RHS       los_dt_1_2_1_2_10_0  3.0256248116303976
    RHS       los_dt_1_2_1_2_10_1  3.0256248116303976
    RHS       los_1_2_1_2_11_0  1.5191417067604314
    RHS       los_1_2_1_2_11_1  1.5191417067604314
    RHS       los_dt_1_2_1_2_11_0  1.7445358983848638
    RHS       los_dt_1_2_1_2_11_1  1.7445358983848638
    RHS       los_1_2_1_3_0_0  -0.16900000000000004
    RHS       los_1_2_1_3_0_1  -0.16900000000000004
    RHS       los_1_2_1_3_1_0  -0.23085829323956997
    RHS       los_1_2_1_3_1_1  -0.23085829323956997
    RHS       los_1_2_1_3_2_0  -0.2308582932395702
    RHS       los_1_2_1_3_2_1  -0.2308582932395702
    RHS       los_1_2_1_3_3_0  -0.16900000000000004
    RHS       los_1_2_1_3_3_1  -0.16900000000000004
    RHS       los_1_2_1_3_4_0  2.144141706760429
    RHS       los_1_2_1_3_4_1  2.144141706760429
    RHS       los_1_2_1_3_5_0  3.8827623747365143
    RHS       los_1_2_1_3_5_1  3.8827623747365143
    RHS       los_1_2_1_3_6_0  4.581
    RHS       los_1_2_1_3_6_1  4.581
    RHS       los_1_2_1_3_7_0  5.632762374736513
    RHS       los_1_2_1_3_7_1  5.632762374736513
    RHS       los_1_2_1_3_8_0  5.175230620005967
    RHS       los_1_2_1_3_8_1  5.175230620005967
    RHS       los_1_2_1_3_9_0  3.331
    RHS       los_1_2_1_3_9_1  3.331
    RHS       los_1_2_1_3_10_0  2.8002306200059652
    RHS       los_1_2_1_3_10_1  2.8002306200059652
    RHS       los_1_2_1_3_11_0  1.5191417067604314
    RHS       los_1_2_1_3_11_1  1.5191417067604314
    RHS       los_0_1_2_1_0_1  -0.16899999999999993
    RHS       los_dt_0_1_2_1_0_1  -0.0040000000000000036
    RHS       los_0_1_2_1_1_1  -0.23085829323956997
    RHS       los_dt_0_1_2_1_1_1  -0.005464101615137551
    RHS       los_0_1_2_1_2_1  -0.23085829323956997
    RHS       los_dt_0_1_2_1_2_1  -0.005464101615137551
    RHS       los_0_1_2_1_9_1  3.331
    RHS       los_dt_0_1_2_1_9_1  3.496
    RHS       los_0_1_2_1_10_1  2.8002306200059652
    RHS       los_dt_0_1_2_1_10_1  3.0256248116303976
    RHS       los_0_1_2_1_11_1  1.5191417067604314
    RHS       los_dt_0_1_2_1_11_1  1.7445358983848638
    RHS       los_0_1_2_1_13_1  0.5240379669417666
    RHS       los_dt_0_1_2_1_13_1  0.7196138354787164
    RHS       los_0_1_2_2_0_1  -0.16899999999999993
    RHS       los_dt_0_1_2_2_0_1  -0.0040000000000000036
    RHS       los_0_1_2_2_1_1  -0.23085829323956997
    RHS       los_dt_0_1_2_2_1_1  -0.005464101615137551
    RHS       los_0_1_2_2_2_1  -0.23085829323956997
    RHS       los_dt_0_1_2_2_2_1  -0.005464101615137551
    RHS       los_0_1_2_2_9_1  3.331
    RHS       los_dt_0_1_2_2_9_1  3.496
    RHS       los_0_1_2_2_10_1  2.8002306200059652
    RHS       los_dt_0_1_2_2_10_1  3.0256248116303976
    RHS       los_0_1_2_2_11_1  1.5191417067604314
    RHS       los_dt_0_1_2_2_11_1  1.7445358983848638
    RHS       los_0_1_2_2_13_1  0.5240379669417666
    RHS       los_dt_0_1_2_2_13_1  0.7196138354787164
    RHS       los_0_1_2_3_0_1  -0.16899999999999993
    RHS       los_0_1_2_3_1_1  -0.23085829323956997
    RHS       los_0_1_2_3_2_1  -0.23085829323956997
    RHS       los_0_1_2_3_9_1  3.331
    RHS       los_0_1_2_3_10_1  2.8002306200059652
    RHS       los_0_1_2_3_11_1  1.5191417067604314
    RHS       los_0_1_2_3_13_1  0.5240379669417666
    RHS       los_0_2_2_1_0_1  -0.16899999999999993
    RHS       los_dt_0_2_2_1_0_1  -0.0040000000000000036
    RHS       los_0_2_2_1_1_1  -0.23085829323956997
    RHS       los_dt_0_2_2_1_1_1  -0.005464101615137551
    RHS       los_0_2_2_1_2_1  -0.23085829323956997
    RHS       los_dt_0_2_2_1_2_1  -0.005464101615137551
    RHS       los_0_2_2_1_9_1  3.331
    RHS       los_dt_0_2_2_1_9_1  3.496
    RHS       los_0_2_2_1_10_1  2.8002306200059652
    RHS       los_dt_0_2_2_1_10_1  3.0256248116303976
    RHS       los_0_2_2_1_11_1  1.5191417067604314
    RHS       los_dt_0_2_2_1_11_1  1.7445358983848638
    RHS       los_0_2_2_1_13_1  0.5240379669417666
    RHS       los_dt_0_2_2_1_13_1  0.7196138354787164
    RHS       los_0_2_2_2_0_1  -0.16899999999999993
    RHS       los_dt_0_2_2_2_0_1  -0.0040000000000000036
    RHS       los_0_2_2_2_1_1  -0.23085829323956997
    RHS       los_dt_0_2_2_2_1_1  -0.005464101615137551
    RHS       los_0_2_2_2_2_1  -0.23085829323956997
    RHS       los_dt_0_2_2_2_2_1  -0.005464101615137551
    RHS       los_0_2_2_2_9_1  3.331
    RHS       los_dt_0_2_2_2_9_1  3.496
    RHS       los_0_2_2_2_10_1  2.8002306200059652
    RHS       los_dt_0_2_2_2_10_1  3.0256248116303976
    RHS       los_0_2_2_2_11_1  1.5191417067604314
    RHS       los_dt_0_2_2_2_11_1  1.7445358983848638
    RHS       los_0_2_2_2_13_1  0.5240379669417666
    RHS       los_dt_0_2_2_2_13_1  0.7196138354787164
    RHS       los_0_2_2_3_0_1  -0.16899999999999993
    RHS       los_0_2_2_3_1_1  -0.23085829323956997
    RHS       los_0_2_2_3_2_1  -0.23085829323956997
    RHS       los_0_2_2_3_9_1  3.331
    RHS       los_0_2_2_3_10_1  2.8002306200059652
    RHS       los_0_2_2_3_11_1  1.5191417067604314
    RHS       los_0_2_2_3_13_1  0.5240379669417666
    RHS       los_1_2_2_1_0_0  -0.16899999999999993
    RHS       los_1_2_2_1_0_1  -0.16899999999999993
    RHS       los_dt_1_2_2_1_0_0  -0.0040000000000000036
    RHS       los_dt_1_2_2_1_0_1  -0.0040000000000000036
    RHS       los_1_2_2_1_1_0  -0.23085829323956997
    RHS       los_1_2_2_1_1_1  -0.23085829323956997
    RHS       los_dt_1_2_2_1_1_0  -0.005464101615137551
    RHS       los_dt_1_2_2_1_1_1  -0.005464101615137551
    RHS       los_1_2_2_1_2_0  -0.23085829323956997
    RHS       los_1_2_2_1_2_1  -0.23085829323956997
    RHS       los_dt_1_2_2_1_2_0  -0.005464101615137551
    RHS       los_dt_1_2_2_1_2_1  -0.005464101615137551
    RHS       los_1_2_2_1_5_0  3.882762374736514
    RHS       los_1_2_2_1_5_1  3.882762374736514
    RHS       los_dt_1_2_2_1_5_0  4.108156566360945
    RHS       los_dt_1_2_2_1_5_1  4.108156566360945
    RHS       los_1_2_2_1_6_0  4.581
    RHS       los_1_2_2_1_6_1  4.581
    RHS       los_dt_1_2_2_1_6_0  4.746
    RHS       los_dt_1_2_2_1_6_1  4.746
    RHS       los_1_2_2_1_7_0  5.632762374736513
    RHS       los_1_2_2_1_7_1  5.632762374736513
    RHS       los_dt_1_2_2_1_7_0  5.858156566360946
    RHS       los_dt_1_2_2_1_7_1  5.858156566360946
    RHS       los_1_2_2_1_8_0  5.175230620005967
    RHS       los_1_2_2_1_8_1  5.175230620005967
    RHS       los_dt_1_2_2_1_8_0  5.400624811630399
    RHS       los_dt_1_2_2_1_8_1  5.400624811630399
    RHS       los_1_2_2_1_9_0  3.331
    RHS       los_1_2_2_1_9_1  3.331
    RHS       los_dt_1_2_2_1_9_0  3.496
    RHS       los_dt_1_2_2_1_9_1  3.496
    RHS       los_1_2_2_1_10_0  2.8002306200059652
    RHS       los_1_2_2_1_10_1  2.8002306200059652
    RHS       los_dt_1_2_2_1_10_0  3.0256248116303976
    RHS       los_dt_1_2_2_1_10_1  3.0256248116303976
    RHS       los_1_2_2_1_11_0  1.5191417067604314
    RHS       los_1_2_2_1_11_1  1.5191417067604314
    RHS       los_dt_1_2_2_1_11_0  1.7445358983848638
    RHS       los_dt_1_2_2_1_11_1  1.7445358983848638
    RHS       los_1_2_2_1_12_0  4.000667291479098
    RHS       los_1_2_2_1_12_1  4.000667291479098
    RHS       los_dt_1_2_2_1_12_0  4.189243695192615
    RHS       los_dt_1_2_2_1_12_1  4.189243695192615
    RHS       los_1_2_2_1_13_0  0.5240379669417666
    RHS       los_1_2_2_1_13_1  0.5240379669417666
    RHS       los_dt_1_2_2_1_13_0  0.7196138354787164
    RHS       los_dt_1_2_2_1_13_1  0.7196138354787164
    RHS       los_1_2_2_1_14_0  -0.20608812459549464
    RHS       los_1_2_2_1_14_1  -0.20608812459549464
    RHS       los_dt_1_2_2_1_14_0  -0.004877825434213001
    RHS       los_dt_1_2_2_1_14_1  -0.004877825434213001
    RHS       los_1_2_2_1_15_0  4.447920793726874
    RHS       los_1_2_2_1_15_1  4.447920793726874
    RHS       los_dt_1_2_2_1_15_0  4.643373237622911
    RHS       los_dt_1_2_2_1_15_1  4.643373237622911
    RHS       los_1_2_2_2_0_0  -0.16899999999999993
    RHS       los_1_2_2_2_0_1  -0.16899999999999993
    RHS       los_dt_1_2_2_2_0_0  -0.0040000000000000036
    RHS       los_dt_1_2_2_2_0_1  -0.0040000000000000036
    RHS       los_1_2_2_2_1_0  -0.23085829323956997
    RHS       los_1_2_2_2_1_1  -0.23085829323956997
    RHS       los_dt_1_2_2_2_1_0  -0.005464101615137551
    RHS       los_dt_1_2_2_2_1_1  -0.005464101615137551
    RHS       los_1_2_2_2_2_0  -0.23085829323956997
    RHS       los_1_2_2_2_2_1  -0.23085829323956997
    RHS       los_dt_1_2_2_2_2_0  -0.005464101615137551
    RHS       los_dt_1_2_2_2_2_1  -0.005464101615137551
    RHS       los_1_2_2_2_5_0  3.882762374736514
    RHS       los_1_2_2_2_5_1  3.882762374736514
    RHS       los_dt_1_2_2_2_5_0  4.108156566360945
    RHS       los_dt_1_2_2_2_5_1  4.108156566360945
    RHS       los_1_2_2_2_6_0  4.581
    RHS       los_1_2_2_2_6_1  4.581
    RHS       los_dt_1_2_2_2_6_0  4.746
    RHS       los_dt_1_2_2_2_6_1  4.746
    RHS       los_1_2_2_2_7_0  5.632762374736513
    RHS       los_1_2_2_2_7_1  5.632762374736513
    RHS       los_dt_1_2_2_2_7_0  5.858156566360946
    RHS       los_dt_1_2_2_2_7_1  5.858156566360946
    RHS       los_1_2_2_2_8_0  5.175230620005967
    RHS       los_1_2_2_2_8_1  5.175230620005967
    RHS       los_dt_1_2_2_2_8_0  5.400624811630399
    RHS       los_dt_1_2_2_2_8_1  5.400624811630399
    RHS       los_1_2_2_2_9_0  3.331
    RHS       los_1_2_2_2_9_1  3.331
    RHS       los_dt_1_2_2_2_9_0  3.496
    RHS       los_dt_1_2_2_2_9_1  3.496
    RHS       los_1_2_2_2_10_0  2.8002306200059652
    RHS       los_1_2_2_2_10_1  2.8002306200059652
    RHS       los_dt_1_2_2_2_10_0  3.0256248116303976
    RHS       los_dt_1_2_2_2_10_1  3.0256248116303976
    RHS       los_1_2_2_2_11_0  1.5191417067604314
    RHS       los_1_2_2_2_11_1  1.5191417067604314
    RHS       los_dt_1_2_2_2_11_0  1.7445358983848638
    RHS       los_dt_1_2_2_2_11_1  1.7445358983848638
    RHS       los_1_2_2_2_12_0  4.000667291479098
    RHS       los_1_2_2_2_12_1  4.000667291479098
    RHS       los_dt_1_2_2_2_12_0  4.189243695192615
    RHS       los_dt_1_2_2_2_12_1  4.189243695192615
    RHS       los_1_2_2_2_13_0  0.5240379669417666
    RHS       los_1_2_2_2_13_1  0.5240379669417666
    RHS       los_dt_1_2_2_2_13_0  0.7196138354787164
    RHS       los_dt_1_2_2_2_13_1  0.7196138354787164
    RHS       los_1_2_2_2_14_0  -0.20608812459549464
    RHS       los_1_2_2_2_14_1  -0.20608812459549464
    RHS       los_dt_1_2_2_2_14_0  -0.004877825434213001
    RHS       los_dt_1_2_2_2_14_1  -0.004877825434213001
    RHS       los_1_2_2_2_15_0  4.447920793726874
    RHS       los_1_2_2_2_15_1  4.447920793726874
    RHS       los_dt_1_2_2_2_15_0  4.643373237622911
    RHS       los_dt_1_2_2_2_15_1  4.643373237622911
    RHS       los_1_2_2_3_0_0  -0.16899999999999993
    RHS       los_1_2_2_3_0_1  -0.16899999999999993
    RHS       los_1_2_2_3_1_0  -0.23085829323956997
    RHS       los_1_2_2_3_1_1  -0.23085829323956997
    RHS       los_1_2_2_3_2_0  -0.23085829323956997
    RHS       los_1_2_2_3_2_1  -0.23085829323956997
    RHS       los_1_2_2_3_5_0  3.882762374736514
    RHS       los_1_2_2_3_5_1  3.882762374736514
    RHS       los_1_2_2_3_6_0  4.581
    RHS       los_1_2_2_3_6_1  4.581
    RHS       los_1_2_2_3_7_0  5.632762374736513
    RHS       los_1_2_2_3_7_1  5.632762374736513
    RHS       los_1_2_2_3_8_0  5.175230620005967
    RHS       los_1_2_2_3_8_1  5.175230620005967
    RHS       los_1_2_2_3_9_0  3.331
    RHS       los_1_2_2_3_9_1  3.331
    RHS       los_1_2_2_3_10_0  2.8002306200059652
    RHS       los_1_2_2_3_10_1  2.8002306200059652
    RHS       los_1_2_2_3_11_0  1.5191417067604314
    RHS       los_1_2_2_3_11_1  1.5191417067604314
    RHS       los_1_2_2_3_12_0  4.000667291479098
    RHS       los_1_2_2_3_12_1  4.000667291479098
    RHS       los_1_2_2_3_13_0  0.5240379669417666
    RHS       los_1_2_2_3_13_1  0.5240379669417666
    RHS       los_1_2_2_3_14_0  -0.20608812459549464
    RHS       los_1_2_2_3_14_1  -0.20608812459549464
    RHS       los_1_2_2_3_15_0  4.447920793726874
    RHS       los_1_2_2_3_15_1  4.447920793726874
    RHS       front_0_1_1_0_0  6.5730514485944305
    RHS       front_0_1_1_1_0  4.702
    RHS       front_0_1_1_2_0  5.9830514485944315
    RHS       front_0_1_1_3_0  5.660949093264126
    RHS       front_0_1_1_4_0  3.822000000000001
    RHS       front_0_1_1_5_0  4.120949093264124
    RHS       front_0_1_1_6_0  3.3156932049383596
    RHS       front_0_1_1_7_0  1.6219999999999999
    RHS       front_0_1_1_8_0  3.905693204938358
    RHS       front_0_1_1_9_0  5.142859069729761
    RHS       front_0_1_1_10_0  5.002
    RHS       front_0_1_1_11_0  6.682859069729761
    RHS       front_0_1_1_0_1  8.309744181237944
    RHS       front_0_1_1_1_1  6.980314852950778
    RHS       front_0_1_1_2_1  6.998906613444399
    RHS       front_0_1_1_3_1  5.940447789231834
    RHS       front_0_1_1_4_1  5.240314687632168
    RHS       front_0_1_1_5_1  7.311142894853157
    RHS       front_0_1_1_6_1  8.221257057916786
    RHS       front_0_1_1_7_1  8.552240461409633
    RHS       front_0_1_1_8_1  9.810048756334915
    RHS       front_0_1_1_9_1  9.237563199557401
    RHS       front_0_1_1_10_1  8.139943953843845
    RHS       front_0_1_1_11_1  9.036332696719871
    RHS       front_0_1_1_0_2  7.397199897338292
    RHS       front_0_1_1_1_2  7.145943581903223
    RHS       front_0_1_1_2_2  6.607668780972622
    RHS       front_0_1_1_3_2  5.101158153162262
    RHS       front_0_1_1_4_2  6.406878611772394
    RHS       front_0_1_1_5_2  7.949927927337809
    RHS       front_0_1_1_6_2  8.165084161721632
    RHS       front_0_1_1_7_2  9.414786401951016
    RHS       front_0_1_1_8_2  9.769535555299916
    RHS       front_0_1_1_9_2  8.308829233013263
    RHS       front_0_1_1_10_2  8.800861121716348
    RHS       front_0_1_1_11_2  8.888756187141013
    RHS       front_0_1_1_0_3  6.995179225300538
    RHS       front_0_1_1_1_3  7.013770985794155
    RHS       front_0_1_1_2_3  5.955312161581588
    RHS       front_0_1_1_3_3  5.255179059981923
    RHS       front_0_1_1_4_3  7.32600726720291
    RHS       front_0_1_1_5_3  8.236121430266538
    RHS       front_0_1_1_6_3  8.567104833759387
    RHS       front_0_1_1_7_3  9.824913128684669
    RHS       front_0_1_1_8_3  9.252427571907157
    RHS       front_0_1_1_9_3  8.1548083261936
    RHS       front_0_1_1_10_3  9.051197069069625
    RHS       front_0_1_1_11_3  8.3246085535877
    RHS       front_0_1_1_0_4  7.131079209553466
    RHS       front_0_1_1_1_4  6.592804408622868
    RHS       front_0_1_1_2_4  5.086293780812511
    RHS       front_0_1_1_3_4  6.392014239422641
    RHS       front_0_1_1_4_4  7.935063554988053
    RHS       front_0_1_1_5_4  8.150219789371878
    RHS       front_0_1_1_6_4  9.399922029601262
    RHS       front_0_1_1_7_4  9.75467118295016
    RHS       front_0_1_1_8_4  8.293964860663507
    RHS       front_0_1_1_9_4  8.785996749366593
    RHS       front_0_1_1_10_4  8.87389181479126
    RHS       front_0_1_1_11_4  7.3823355249885445
    RHS       front_0_1_1_0_5  3.905693204938359
    RHS       front_0_1_1_1_5  5.142859069729761
    RHS       front_0_1_1_2_5  5.002
    RHS       front_0_1_1_3_5  6.682859069729761
    RHS       front_0_1_1_4_5  6.573051448594432
    RHS       front_0_1_1_5_5  4.702
    RHS       front_0_1_1_6_5  5.9830514485944315
    RHS       front_0_1_1_7_5  5.660949093264126
    RHS       front_0_1_1_8_5  3.822000000000001
    RHS       front_0_1_1_9_5  4.120949093264126
    RHS       front_0_1_1_10_5  3.3156932049383614
    RHS       front_0_1_1_11_5  1.6219999999999999
    RHS       front_0_1_2_0_0  6.5730514485944305
    RHS       front_0_1_2_1_0  4.702
    RHS       front_0_1_2_2_0  5.9830514485944315
    RHS       front_0_1_2_3_0  5.660949093264126
    RHS       front_0_1_2_4_0  3.822000000000001
    RHS       front_0_1_2_5_0  4.120949093264124
    RHS       front_0_1_2_6_0  3.3156932049383596
    RHS       front_0_1_2_7_0  1.6219999999999999
    RHS       front_0_1_2_8_0  3.905693204938358
    RHS       front_0_1_2_9_0  5.142859069729761
    RHS       front_0_1_2_10_0  5.002
    RHS       front_0_1_2_11_0  6.682859069729761
    RHS       front_0_1_2_0_1  8.309744181237944
    RHS       front_0_1_2_1_1  6.980314852950778
    RHS       front_0_1_2_2_1  6.998906613444399
    RHS       front_0_1_2_3_1  5.940447789231834
    RHS       front_0_1_2_4_1  5.240314687632168
    RHS       front_0_1_2_5_1  7.311142894853157
    RHS       front_0_1_2_6_1  8.221257057916786
    RHS       front_0_1_2_7_1  8.552240461409633
    RHS       front_0_1_2_8_1  9.810048756334915
    RHS       front_0_1_2_9_1  9.237563199557401
    RHS       front_0_1_2_10_1  8.139943953843845
    RHS       front_0_1_2_11_1  9.036332696719871
    RHS       front_0_1_2_0_2  7.397199897338292
    RHS       front_0_1_2_1_2  7.145943581903223
    RHS       front_0_1_2_2_2  6.607668780972622
    RHS       front_0_1_2_3_2  5.101158153162262
    RHS       front_0_1_2_4_2  6.406878611772394
    RHS       front_0_1_2_5_2  7.949927927337809
    RHS       front_0_1_2_6_2  8.165084161721632
    RHS       front_0_1_2_7_2  9.414786401951016
    RHS       front_0_1_2_8_2  9.769535555299916
    RHS       front_0_1_2_9_2  8.308829233013263
    RHS       front_0_1_2_10_2  8.800861121716348
    RHS       front_0_1_2_11_2  8.888756187141013
    RHS       front_0_1_2_0_3  6.995179225300538
    RHS       front_0_1_2_1_3  7.013770985794155
    RHS       front_0_1_2_2_3  5.955312161581588
    RHS       front_0_1_2_3_3  5.255179059981923
    RHS       front_0_1_2_4_3  7.32600726720291
    RHS       front_0_1_2_5_3  8.236121430266538
    RHS       front_0_1_2_6_3  8.567104833759387
    RHS       front_0_1_2_7_3  9.824913128684669
    RHS       front_0_1_2_8_3  9.252427571907157
    RHS       front_0_1_2_9_3  8.1548083261936
    RHS       front_0_1_2_10_3  9.051197069069625
    RHS       front_0_1_2_11_3  8.3246085535877
    RHS       front_0_1_2_0_4  7.131079209553466
    RHS       front_0_1_2_1_4  6.592804408622868
    RHS       front_0_1_2_2_4  5.086293780812511
    RHS       front_0_1_2_3_4  6.392014239422641
    RHS       front_0_1_2_4_4  7.935063554988053
    RHS       front_0_1_2_5_4  8.150219789371878
    RHS       front_0_1_2_6_4  9.399922029601262
    RHS       front_0_1_2_7_4  9.75467118295016
    RHS       front_0_1_2_8_4  8.293964860663507
    RHS       front_0_1_2_9_4  8.785996749366593
    RHS       front_0_1_2_10_4  8.87389181479126
    RHS       front_0_1_2_11_4  7.3823355249885445
    RHS       front_0_1_2_0_5  3.905693204938359
    RHS       front_0_1_2_1_5  5.142859069729761
    RHS       front_0_1_2_2_5  5.002
    RHS       front_0_1_2_3_5  6.682859069729761
    RHS       front_0_1_2_4_5  6.573051448594432
    RHS       front_0_1_2_5_5  4.702
    RHS       front_0_1_2_6_5  5.9830514485944315
    RHS       front_0_1_2_7_5  5.660949093264126
    RHS       front_0_1_2_8_5  3.822000000000001
    RHS       front_0_1_2_9_5  4.120949093264126
    RHS       front_0_1_2_10_5  3.3156932049383614
    RHS       front_0_1_2_11_5  1.6219999999999999
    RHS       front_0_1_3_0_0  6.5730514485944305
    RHS       front_0_1_3_1_0  4.702
    RHS       front_0_1_3_2_0  5.9830514485944315
    RHS       front_0_1_3_3_0  5.660949093264126
    RHS       front_0_1_3_4_0  3.822000000000001
    RHS       front_0_1_3_5_0  4.120949093264124
    RHS       front_0_1_3_6_0  3.3156932049383596
    RHS       front_0_1_3_7_0  1.6219999999999999
    RHS       front_0_1_3_8_0  3.905693204938358
    RHS       front_0_1_3_9_0  5.142859069729761
    RHS       front_0_1_3_10_0  5.002
    RHS       front_0_1_3_11_0  6.682859069729761
    RHS       front_0_1_3_0_1  8.106490684085461
    RHS       front_0_1_3_1_1  6.7770613557982955
    RHS       front_0_1_3_2_1  6.795653116291916
    RHS       front_0_1_3_3_1  5.7371942920793515
    RHS       front_0_1_3_4_1  5.037061190479685
    RHS       front_0_1_3_5_1  7.107889397700674
    RHS       front_0_1_3_6_1  8.018003560764301
    RHS       front_0_1_3_7_1  8.34898696425715
    RHS       front_0_1_3_8_1  9.606795259182432
    RHS       front_0_1_3_9_1  9.034309702404919
    RHS       front_0_1_3_10_1  7.9366904566913625
    RHS       front_0_1_3_11_1  8.833079199567388
    RHS       front_0_1_3_0_2  7.1790820278360545
    RHS       front_0_1_3_1_2  6.927825712400985
    RHS       front_0_1_3_2_2  6.389550911470385
    RHS       front_0_1_3_3_2  4.883040283660025
    RHS       front_0_1_3_4_2  6.188760742270155
    RHS       front_0_1_3_5_2  7.731810057835572
    RHS       front_0_1_3_6_2  7.946966292219393
    RHS       front_0_1_3_7_2  9.19666853244878
    RHS       front_0_1_3_8_2  9.551417685797677
    RHS       front_0_1_3_9_2  8.090711363511026
    RHS       front_0_1_3_10_2  8.582743252214112
    RHS       front_0_1_3_11_2  8.670638317638776
    RHS       front_0_1_3_0_3  6.777061355798299
    RHS       front_0_1_3_1_3  6.795653116291916
    RHS       front_0_1_3_2_3  5.7371942920793515
    RHS       front_0_1_3_3_3  5.037061190479685
    RHS       front_0_1_3_4_3  7.107889397700671
    RHS       front_0_1_3_5_3  8.018003560764301
    RHS       front_0_1_3_6_3  8.34898696425715
    RHS       front_0_1_3_7_3  9.606795259182432
    RHS       front_0_1_3_8_3  9.034309702404919
    RHS       front_0_1_3_9_3  7.9366904566913625
    RHS       front_0_1_3_10_3  8.833079199567386
    RHS       front_0_1_3_11_3  8.106490684085461
    RHS       front_0_1_3_0_4  6.927825712400983
    RHS       front_0_1_3_1_4  6.389550911470385
    RHS       front_0_1_3_2_4  4.883040283660028
    RHS       front_0_1_3_3_4  6.1887607422701585
    RHS       front_0_1_3_4_4  7.73181005783557
    RHS       front_0_1_3_5_4  7.946966292219393
    RHS       front_0_1_3_6_4  9.19666853244878
    RHS       front_0_1_3_7_4  9.551417685797677
    RHS       front_0_1_3_8_4  8.090711363511025
    RHS       front_0_1_3_9_4  8.582743252214108
    RHS       front_0_1_3_10_4  8.670638317638776
    RHS       front_0_1_3_11_4  7.17908202783606
    RHS       front_0_1_3_0_5  3.905693204938359
    RHS       front_0_1_3_1_5  5.142859069729761
    RHS       front_0_1_3_2_5  5.002
    RHS       front_0_1_3_3_5  6.682859069729761
    RHS       front_0_1_3_4_5  6.573051448594432
    RHS       front_0_1_3_5_5  4.702
    RHS       front_0_1_3_6_5  5.9830514485944315
    RHS       front_0_1_3_7_5  5.660949093264126
    RHS       front_0_1_3_8_5  3.822000000000001
    RHS       front_0_1_3_9_5  4.120949093264126
    RHS       front_0_1_3_10_5  3.3156932049383614
    RHS       front_0_1_3_11_5  1.6219999999999999
    RHS       seg_1_0_0_0_1  3.331
    RHS       seg_1_0_0_3_1  4.581
    RHS       seg_any_1_0_0  1
    RHS       seg_1_0_1_0_0  3.331
    RHS       seg_1_0_1_0_1  3.331
    RHS       seg_1_0_1_1_0  -0.16900000000000004
    RHS       seg_1_0_1_1_1  -0.16900000000000004
    RHS       seg_1_0_1_3_0  4.581
    RHS       seg_1_0_1_3_1  4.581
    RHS       seg_any_1_0_1  1
    RHS       seg_1_0_2_0_0  3.331
    RHS       seg_1_0_2_0_1  3.331
    RHS       seg_1_0_2_1_0  -0.16900000000000004
    RHS       seg_1_0_2_1_1  -0.16900000000000004
    RHS       seg_1_0_2_3_0  4.581
    RHS       seg_1_0_2_3_1  4.581
    RHS       seg_any_1_0_2  1
    RHS       seg_1_1_0_1_1  -0.16900000000000004
    RHS       seg_1_1_0_2_1  -0.16900000000000004
    RHS       seg_any_1_1_0  1
    RHS       seg_1_1_1_0_0  3.331
    RHS       seg_1_1_1_0_1  3.331
    RHS       seg_1_1_1_1_0  -0.16900000000000004
    RHS       seg_1_1_1_1_1  -0.16900000000000004
    RHS       seg_1_1_1_2_0  -0.16900000000000004
    RHS       seg_1_1_1_2_1  -0.16900000000000004
    RHS       seg_1_1_1_3_0  4.581
    RHS       seg_1_1_1_3_1  4.581
    RHS       seg_any_1_1_1  1
    RHS       seg_1_1_2_0_0  3.331
    RHS       seg_1_1_2_0_1  3.331
    RHS       seg_1_1_2_1_0  -0.16900000000000004
    RHS       seg_1_1_2_1_1  -0.16900000000000004
    RHS       seg_1_1_2_2_0  -0.16900000000000004
    RHS       seg_1_1_2_2_1  -0.16900000000000004
    RHS       seg_1_1_2_3_0  4.581
    RHS       seg_1_1_2_3_1  4.581
    RHS       seg_any_1_1_2  1
    RHS       seg_1_2_0_0_1  4.000667291479098
    RHS       seg_1_2_0_1_1  3.331
    RHS       seg_1_2_0_2_1  0.524037966941766
    RHS       seg_1_2_0_3_1  -0.16900000000000004
    RHS       seg_any_1_2_0  1
    RHS       seg_1_2_1_0_0  4.000667291479098
    RHS       seg_1_2_1_0_1  4.000667291479098
    RHS       seg_1_2_1_1_0  3.331
    RHS       seg_1_2_1_1_1  3.331
    RHS       seg_1_2_1_2_0  0.524037966941766
    RHS       seg_1_2_1_2_1  0.524037966941766
    RHS       seg_1_2_1_3_0  -0.16900000000000004
    RHS       seg_1_2_1_3_1  -0.16900000000000004
    RHS       seg_1_2_1_4_0  -0.20608812459549464
    RHS       seg_1_2_1_4_1  -0.20608812459549464
    RHS       seg_any_1_2_1  1
    RHS       seg_1_2_2_0_0  4.000667291479098
    RHS       seg_1_2_2_0_1  4.000667291479098
    RHS       seg_1_2_2_1_0  3.331
    RHS       seg_1_2_2_1_1  3.331
    RHS       seg_1_2_2_2_0  0.524037966941766
    RHS       seg_1_2_2_2_1  0.524037966941766
    RHS       seg_1_2_2_3_0  -0.16900000000000004
    RHS       seg_1_2_2_3_1  -0.16900000000000004
    RHS       seg_1_2_2_4_0  -0.20608812459549464
    RHS       seg_1_2_2_4_1  -0.20608812459549464
    RHS       seg_any_1_2_2  1
    RHS       seg_2_0_0_0_1  3.331
    RHS       seg_2_0_0_3_1  4.581
    RHS       seg_any_2_0_0  1
    RHS       seg_2_0_1_0_0  3.331
    RHS       seg_2_0_1_0_1  3.331
    RHS       seg_2_0_1_1_0  -0.16900000000000004
    RHS       seg_2_0_1_1_1  -0.16900000000000004
    RHS       seg_2_0_1_3_0  4.581
    RHS       seg_2_0_1_3_1  4.581
    RHS       seg_any_2_0_1  1
    RHS       seg_2_0_2_0_0  3.331
    RHS       seg_2_0_2_0_1  3.331
    RHS       seg_2_0_2_1_0  -0.16900000000000004
    RHS       seg_2_0_2_1_1  -0.16900000000000004
    RHS       seg_2_0_2_3_0  4.581
    RHS       seg_2_0_2_3_1  4.581
    RHS       seg_any_2_0_2  1
    RHS       seg_2_1_0_1_1  -0.16900000000000004
    RHS       seg_2_1_0_2_1  -0.16900000000000004
    RHS       seg_any_2_1_0  1
    RHS       seg_2_1_1_0_0  3.331
    RHS       seg_2_1_1_0_1  3.331
    RHS       seg_2_1_1_1_0  -0.16900000000000004
    RHS       seg_2_1_1_1_1  -0.16900000000000004
    RHS       seg_2_1_1_2_0  -0.16900000000000004
    RHS       seg_2_1_1_2_1  -0.16900000000000004
    RHS       seg_2_1_1_3_0  4.581
    RHS       seg_2_1_1_3_1  4.581
    RHS       seg_any_2_1_1  1
    RHS       seg_2_1_2_0_0  3.331
    RHS       seg_2_1_2_0_1  3.331
    RHS       seg_2_1_2_1_0  -0.16900000000000004
    RHS       seg_2_1_2_1_1  -0.16900000000000004
    RHS       seg_2_1_2_2_0  -0.16900000000000004
    RHS       seg_2_1_2_2_1  -0.16900000000000004
    RHS       seg_2_1_2_3_0  4.581
    RHS       seg_2_1_2_3_1  4.581
    RHS       seg_any_2_1_2  1
    RHS       seg_2_2_0_0_1  4.000667291479098
    RHS       seg_2_2_0_1_1  3.331
    RHS       seg_2_2_0_2_1  0.524037966941766
    RHS       seg_2_2_0_3_1  -0.16900000000000004
    RHS       seg_any_2_2_0  1
    RHS       seg_2_2_1_0_0  4.000667291479098
    RHS       seg_2_2_1_0_1  4.000667291479098
    RHS       seg_2_2_1_1_0  3.331
    RHS       seg_2_2_1_1_1  3.331
    RHS       seg_2_2_1_2_0  0.524037966941766
    RHS       seg_2_2_1_2_1  0.524037966941766
    RHS       seg_2_2_1_3_0  -0.16900000000000004
    RHS       seg_2_2_1_3_1  -0.16900000000000004
    RHS       seg_2_2_1_4_0  -0.20608812459549464
    RHS       seg_2_2_1_4_1  -0.20608812459549464
    RHS       seg_any_2_2_1  1
    RHS       seg_2_2_2_0_0  4.000667291479098
    RHS       seg_2_2_2_0_1  4.000667291479098
    RHS       seg_2_2_2_1_0  3.331
    RHS       seg_2_2_2_1_1  3.331
    RHS       seg_2_2_2_2_0  0.524037966941766
    RHS       seg_2_2_2_2_1  0.524037966941766
    RHS       seg_2_2_2_3_0  -0.16900000000000004
    RHS       seg_2_2_2_3_1  -0.16900000000000004
    RHS       seg_2_2_2_4_0  -0.20608812459549464
    RHS       seg_2_2_2_4_1  -0.20608812459549464
    RHS       seg_any_2_2_2  1
    RHS       sweep_0_1_0_xp_2  1.9110000000000005
    RHS       sweep_0_1_0_yp_2  0.811
    RHS       sweep_any_0_1_0  1
    RHS       sweep_0_2_0_xp_2  1.9110000000000005
    RHS       sweep_0_2_0_yp_2  0.811
    RHS       sweep_any_0_2_0  1
    RHS       sweep_1_2_0_xp_2  4.412000000000001
    RHS       sweep_any_1_2_0  1
    RHS       sweep_0_1_1_xp_0  1.9110000000000005
    RHS       sweep_0_1_1_xp_1  2.3510000000000004
    RHS       sweep_0_1_1_xp_2  1.9110000000000005
    RHS       sweep_0_1_1_xn_0  2.501
    RHS       sweep_0_1_1_xn_1  2.941
    RHS       sweep_0_1_1_xn_2  2.501
    RHS       sweep_0_1_1_yp_0  0.811
    RHS       sweep_0_1_1_yp_1  1.251
    RHS       sweep_0_1_1_yp_2  0.811
    RHS       sweep_0_1_1_yn_0  2.351
    RHS       sweep_0_1_1_yn_1  2.791
    RHS       sweep_0_1_1_yn_2  2.351
    RHS       sweep_any_0_1_1  1
    RHS       sweep_0_2_1_xp_0  1.9110000000000005
    RHS       sweep_0_2_1_xp_1  2.3510000000000004
    RHS       sweep_0_2_1_xp_2  1.9110000000000005
    RHS       sweep_0_2_1_xn_0  2.501
    RHS       sweep_0_2_1_xn_1  2.941
    RHS       sweep_0_2_1_xn_2  2.501
    RHS       sweep_0_2_1_yp_0  0.811
    RHS       sweep_0_2_1_yp_1  1.251
    RHS       sweep_0_2_1_yp_2  0.811
    RHS       sweep_0_2_1_yn_0  2.351
    RHS       sweep_0_2_1_yn_1  2.791
    RHS       sweep_0_2_1_yn_2  2.351
    RHS       sweep_any_0_2_1  1
    RHS       sweep_1_2_1_xp_0  4.412000000000001
    RHS       sweep_1_2_1_xp_1  5.292000000000001
    RHS       sweep_1_2_1_xp_2  4.412000000000001
    RHS       sweep_1_2_1_xn_0  4.412000000000001
    RHS       sweep_1_2_1_xn_1  5.292000000000002
    RHS       sweep_1_2_1_xn_2  4.412000000000001
    RHS       sweep_1_2_1_yp_0  3.162
    RHS       sweep_1_2_1_yp_1  4.042
    RHS       sweep_1_2_1_yp_2  3.162
    RHS       sweep_1_2_1_yn_0  3.162
    RHS       sweep_1_2_1_yn_1  4.042
    RHS       sweep_1_2_1_yn_2  3.162
    RHS       sweep_any_1_2_1  1
    RHS       sweep_0_1_2_xp_0  1.9110000000000005
    RHS       sweep_0_1_2_xp_1  2.3510000000000004
    RHS       sweep_0_1_2_xp_2  1.9110000000000005
    RHS       sweep_0_1_2_xn_0  2.501
    RHS       sweep_0_1_2_xn_1  2.941
    RHS       sweep_0_1_2_xn_2  2.501
    RHS       sweep_0_1_2_yp_0  0.811
    RHS       sweep_0_1_2_yp_1  1.251
    RHS       sweep_0_1_2_yp_2  0.811
    RHS       sweep_0_1_2_yn_0  2.351
    RHS       sweep_0_1_2_yn_1  2.791
    RHS       sweep_0_1_2_yn_2  2.351
    RHS       sweep_any_0_1_2  1
    RHS       sweep_0_2_2_xp_0  1.9110000000000005
    RHS       sweep_0_2_2_xp_1  2.3510000000000004
    RHS       sweep_0_2_2_xp_2  1.9110000000000005
    RHS       sweep_0_2_2_xn_0  2.501
    RHS       sweep_0_2_2_xn_1  2.941
    RHS       sweep_0_2_2_xn_2  2.501
    RHS       sweep_0_2_2_yp_0  0.811
    RHS       sweep_0_2_2_yp_1  1.251
    RHS       sweep_0_2_2_yp_2  0.811
    RHS       sweep_0_2_2_yn_0  2.351
    RHS       sweep_0_2_2_yn_1  2.791
    RHS       sweep_0_2_2_yn_2  2.351
    RHS       sweep_any_0_2_2  1
    RHS       sweep_1_2_2_xp_0  4.412000000000001
    RHS       sweep_1_2_2_xp_1  5.292000000000001
    RHS       sweep_1_2_2_xp_2  4.412000000000001
    RHS       sweep_1_2_2_xn_0  4.412000000000001
    RHS       sweep_1_2_2_xn_1  5.292000000000002
    RHS       sweep_1_2_2_xn_2  4.412000000000001
    RHS       sweep_1_2_2_yp_0  3.162
    RHS       sweep_1_2_2_yp_1  4.042
    RHS       sweep_1_2_2_yp_2  3.162
    RHS       sweep_1_2_2_yn_0  3.162
    RHS       sweep_1_2_2_yn_1  4.042
    RHS       sweep_1_2_2_yn_2  3.162
    RHS       sweep_any_1_2_2  1
    RHS       wq_one    1
    RHS       wN_left   3
    RHS       target_0_1_0  -0.16900000000000004
    RHS       target_0_1_1  4.581
    RHS       target_0_1_2  3.331
    RHS       target_0_1_3  -0.16900000000000004
    RHS       target_0_2_0  -0.16900000000000004
    RHS       target_0_2_1  4.581
    RHS       target_0_2_2  3.331
    RHS       target_0_2_3  -0.16900000000000004
    RHS       target_0_3_0  -0.16900000000000004
    RHS       target_0_3_1  4.581
    RHS       target_0_3_2  3.331
    RHS       target_0_3_3  -0.16900000000000004
    RHS       target_1_2_0  -0.16899999999999998
    RHS       target_1_2_1  4.581
    RHS       target_1_2_2  3.3310000000000004
    RHS       target_1_2_3  -0.16900000000000004
    RHS       target_1_3_0  -0.16899999999999998
    RHS       target_1_3_1  4.581
    RHS       target_1_3_2  3.3310000000000004
    RHS       target_1_3_3  -0.16900000000000004
    RHS       wcost_0_0_0  10.238615552061052
    RHS       wcost_0_0_1  11.290900383472774
    RHS       wcost_0_0_2  11.390466521092826
    RHS       wcost_0_0_3  10.522155923037836
    RHS       wcost_0_0_4  8.818161006606505
    RHS       wcost_0_0_5  8.45653512333991
    RHS       wcost_0_0_6  7.573696963551804
    RHS       wcost_0_0_7  6.304050634122079
    RHS       wcost_0_0_8  4.840888279333776
    RHS       wcost_0_0_9  4.782014255397291
    RHS       wcost_0_0_10  4.761340447468945
    RHS       wcost_0_0_11  4.78201425539729
    RHS       wcost_0_0_12  4.840888279333777
    RHS       wcost_0_0_13  6.84763505509522
    RHS       wcost_0_0_14  8.578110005009968
    RHS       wcost_0_0_15  9.768864004747986
    RHS       wcost_1_0_0  9.996434525491892
    RHS       wcost_1_0_1  11.048719356903618
    RHS       wcost_1_0_2  11.148285494523668
    RHS       wcost_1_0_3  10.279974896468678
    RHS       wcost_1_0_4  8.575979980037344
    RHS       wcost_1_0_5  8.21435409677075
    RHS       wcost_1_0_6  7.331515936982645
    RHS       wcost_1_0_7  6.0618696075529215
    RHS       wcost_1_0_8  4.598707252764617
    RHS       wcost_1_0_9  4.539833228828131
    RHS       wcost_1_0_10  4.5191594208997845
    RHS       wcost_1_0_11  4.539833228828131
    RHS       wcost_1_0_12  4.598707252764617
    RHS       wcost_1_0_13  6.60545402852606
    RHS       wcost_1_0_14  8.335928978440807
    RHS       wcost_1_0_15  9.526682978178826
BOUNDS
 FX BND       rx_0_0    2.67
 FX BND       ry_0_0    2.52
 FX BND       xi_0_0    0
 FX BND       rx_0_1    2.67
 FX BND       ry_0_1    2.52
 FX BND       xi_0_1    0
 FX BND       rx_0_2    2.67
 FX BND       ry_0_2    2.52
 FX BND       xi_0_2    0
 FX BND       rx_0_3    2.67
 FX BND       ry_0_3    2.52
 FX BND       xi_0_3    0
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
 FX BND       rx_1_0    2.27
 FX BND       ry_1_0    1.87
 FX BND       xi_1_0    0
 LO BND       rx_1_1    0.16899999999999998
 UP BND       rx_1_1    4.581
 LO BND       ry_1_1    0.16899999999999998
 UP BND       ry_1_1    3.331
 UP BND       xi_1_1    0.22
 LO BND       rx_1_2    0.16899999999999998
 UP BND       rx_1_2    4.581
 LO BND       ry_1_2    0.16899999999999998
 UP BND       ry_1_2    3.331
 UP BND       xi_1_2    0.22
 LO BND       rx_1_3    0.16899999999999998
 UP BND       rx_1_3    4.581
 LO BND       ry_1_3    0.16899999999999998
 UP BND       ry_1_3    3.331
 UP BND       xi_1_3    0.22
 FX BND       bori_1_0_0  0
 FX BND       bori_1_0_1  0
 FX BND       bori_1_0_2  0
 FX BND       bori_1_0_3  0
 FX BND       bori_1_0_4  0
 FX BND       bori_1_0_5  0
 FX BND       bori_1_0_6  1
 FX BND       bori_1_0_7  0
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
 LO BND       a_1_0     -0.1
 UP BND       a_1_0     0.1
 UP BND       sigma_1_0  0.88
 LO BND       dx_1_0    -0.88
 UP BND       dx_1_0    0.88
 LO BND       dy_1_0    -0.88
 UP BND       dy_1_0    0.88
 LO BND       a_1_1     -0.1
 UP BND       a_1_1     0.1
 UP BND       sigma_1_1  0.88
 LO BND       dx_1_1    -0.88
 UP BND       dx_1_1    0.88
 LO BND       dy_1_1    -0.88
 UP BND       dy_1_1    0.88
 LO BND       a_1_2     -0.1
 UP BND       a_1_2     0.1
 UP BND       sigma_1_2  0.88
 LO BND       dx_1_2    -0.88
 UP BND       dx_1_2    0.88
 LO BND       dy_1_2    -0.88
 UP BND       dy_1_2    0.88
 FX BND       rx_2_0    1.4181797703877337
 FX BND       ry_2_0    1.6602447294515845
 FX BND       xi_2_0    0.05182022961231907
 LO BND       rx_2_1    0.16899999999999998
 UP BND       rx_2_1    4.581
 LO BND       ry_2_1    0.16899999999999998
 UP BND       ry_2_1    3.331
 UP BND       xi_2_1    0.22
 LO BND       rx_2_2    0.16899999999999998
 UP BND       rx_2_2    4.581
 LO BND       ry_2_2    0.16899999999999998
 UP BND       ry_2_2    3.331
 UP BND       xi_2_2    0.22
 LO BND       rx_2_3    0.16899999999999998
 UP BND       rx_2_3    4.581
 LO BND       ry_2_3    0.16899999999999998
 UP BND       ry_2_3    3.331
 UP BND       xi_2_3    0.22
 FX BND       bori_2_0_0  0
 FX BND       bori_2_0_1  0
 FX BND       bori_2_0_2  1
 FX BND       bori_2_0_3  0
 FX BND       bori_2_0_4  0
 FX BND       bori_2_0_5  0
 FX BND       bori_2_0_6  0
 FX BND       bori_2_0_7  0
 FX BND       bori_2_0_8  0
 FX BND       bori_2_0_9  0
 FX BND       bori_2_0_10  0
 FX BND       bori_2_0_11  0
 BV BND       bori_2_1_0
 BV BND       bori_2_1_1
 BV BND       bori_2_1_2
 BV BND       bori_2_1_3
 BV BND       bori_2_1_4
 BV BND       bori_2_1_5
 BV BND       bori_2_1_6
 BV BND       bori_2_1_7
 BV BND       bori_2_1_8
 BV BND       bori_2_1_9
 BV BND       bori_2_1_10
 BV BND       bori_2_1_11
 BV BND       bori_2_2_0
 BV BND       bori_2_2_1
 BV BND       bori_2_2_2
 BV BND       bori_2_2_3
 BV BND       bori_2_2_4
 BV BND       bori_2_2_5
 BV BND       bori_2_2_6
 BV BND       bori_2_2_7
 BV BND       bori_2_2_8
 BV BND       bori_2_2_9
 BV BND       bori_2_2_10
 BV BND       bori_2_2_11
 BV BND       bori_2_3_0
 BV BND       bori_2_3_1
 BV BND       bori_2_3_2
 BV BND       bori_2_3_3
 BV BND       bori_2_3_4
 BV BND       bori_2_3_5
 BV BND       bori_2_3_6
 BV BND       bori_2_3_7
 BV BND       bori_2_3_8
 BV BND       bori_2_3_9
 BV BND       bori_2_3_10
 BV BND       bori_2_3_11
 LO BND       a_2_0     -0.1
 UP BND       a_2_0     0.1
 UP BND       sigma_2_0  0.88
 LO BND       dx_2_0    -0.88
 UP BND       dx_2_0    0.88
 LO BND       dy_2_0    -0.88
 UP BND       dy_2_0    0.88
 LO BND       a_2_1     -0.1
 UP BND       a_2_1     0.1
 UP BND       sigma_2_1  0.88
 LO BND       dx_2_1    -0.88
 UP BND       dx_2_1    0.88
 LO BND       dy_2_1    -0.88
 UP BND       dy_2_1    0.88
 LO BND       a_2_2     -0.1
 UP BND       a_2_2     0.1
 UP BND       sigma_2_2  0.88
 LO BND       dx_2_2    -0.88
 UP BND       dx_2_2    0.88
 LO BND       dy_2_2    -0.88
 UP BND       dy_2_2    0.88
 FX BND       lead_x_0_0  0
 FX BND       lead_y_0_0  0
 FX BND       lead_x_0_1  0
 FX BND       lead_y_0_1  0
 FX BND       lead_x_0_2  0
 FX BND       lead_y_0_2  0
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
 FX BND       lead_x_2_0  0.05182022961231909
 FX BND       lead_y_2_0  0.08975527054842189
 LO BND       lead_x_2_1  -0.44
 UP BND       lead_x_2_1  0.44
 LO BND       lead_y_2_1  -0.44
 UP BND       lead_y_2_1  0.44
 LO BND       lead_x_2_2  -0.44
 UP BND       lead_x_2_2  0.44
 LO BND       lead_y_2_2  -0.44
 UP BND       lead_y_2_2  0.44
 FX BND       psi_0_0   4.1887902047863905
 UP BND       psi_0_1   5.759586531581287
 UP BND       psi_0_2   5.759586531581287
 UP BND       psi_0_3   5.759586531581287
 LO BND       dpsibar_0_0  -1.0471975511965976
 UP BND       dpsibar_0_0  1.0471975511965976
 BV BND       bdisc1_0_0
 BV BND       bdisc2_0_0
 LO BND       dpsibar_0_1  -1.0471975511965976
 UP BND       dpsibar_0_1  1.0471975511965976
 BV BND       bdisc1_0_1
 BV BND       bdisc2_0_1
 LO BND       dpsibar_0_2  -1.0471975511965976
 UP BND       dpsibar_0_2  1.0471975511965976
 BV BND       bdisc1_0_2
 BV BND       bdisc2_0_2
 FX BND       psi_1_0   3.141592653589793
 UP BND       psi_1_1   5.759586531581287
 UP BND       psi_1_2   5.759586531581287
 UP BND       psi_1_3   5.759586531581287
 LO BND       dpsibar_1_0  -1.0471975511965976
 UP BND       dpsibar_1_0  1.0471975511965976
 BV BND       bdisc1_1_0
 BV BND       bdisc2_1_0
 LO BND       dpsibar_1_1  -1.0471975511965976
 UP BND       dpsibar_1_1  1.0471975511965976
 BV BND       bdisc1_1_1
 BV BND       bdisc2_1_1
 LO BND       dpsibar_1_2  -1.0471975511965976
 UP BND       dpsibar_1_2  1.0471975511965976
 BV BND       bdisc1_1_2
 BV BND       bdisc2_1_2
 FX BND       psi_2_0   1.0471975511965976
 UP BND       psi_2_1   5.759586531581287
 UP BND       psi_2_2   5.759586531581287
 UP BND       psi_2_3   5.759586531581287
 LO BND       dpsibar_2_0  -1.0471975511965976
 UP BND       dpsibar_2_0  1.0471975511965976
 BV BND       bdisc1_2_0
 BV BND       bdisc2_2_0
 LO BND       dpsibar_2_1  -1.0471975511965976
 UP BND       dpsibar_2_1  1.0471975511965976
 BV BND       bdisc1_2_1
 BV BND       bdisc2_2_1
 LO BND       dpsibar_2_2  -1.0471975511965976
 UP BND       dpsibar_2_2  1.0471975511965976
 BV BND       bdisc1_2_2
 BV BND       bdisc2_2_2
 BV BND       bcon_0_1_0
 BV BND       bcon_0_1_1
 BV BND       bcon_0_1_2
 BV BND       bcon_0_1_3
 BV BND       bcon_0_2_0
 BV BND       bcon_0_2_1
 BV BND       bcon_0_2_2
 BV BND       bcon_0_2_3
 BV BND       bcon_1_2_0
 BV BND       bcon_1_2_1
 BV BND       bcon_1_2_2
 BV BND       bcon_1_2_3
 BV BND       blos_0_1_0_0_6
 BV BND       blos_0_1_0_0_7
 BV BND       blos_0_1_0_0_8
 BV BND       blos_0_1_0_1_6
 BV BND       blos_0_1_0_1_7
 BV BND       blos_0_1_0_1_8
 BV BND       blos_0_1_0_2_6
 BV BND       blos_0_1_0_2_7
 BV BND       blos_0_1_0_2_8
 BV BND       blos_0_1_0_3_6
 BV BND       blos_0_1_0_3_7
 BV BND       blos_0_1_0_3_8
 BV BND       blos_0_2_0_0_6
 BV BND       blos_0_2_0_0_7
 BV BND       blos_0_2_0_0_8
 BV BND       blos_0_2_0_1_6
 BV BND       blos_0_2_0_1_7
 BV BND       blos_0_2_0_1_8
 BV BND       blos_0_2_0_2_6
 BV BND       blos_0_2_0_2_7
 BV BND       blos_0_2_0_2_8
 BV BND       blos_0_2_0_3_6
 BV BND       blos_0_2_0_3_7
 BV BND       blos_0_2_0_3_8
 BV BND       blos_1_2_0_0_6
 BV BND       blos_1_2_0_0_7
 BV BND       blos_1_2_0_0_8
 BV BND       blos_1_2_0_0_9
 BV BND       blos_1_2_0_1_0
 BV BND       blos_1_2_0_1_1
 BV BND       blos_1_2_0_1_2
 BV BND       blos_1_2_0_1_4
 BV BND       blos_1_2_0_1_5
 BV BND       blos_1_2_0_1_6
 BV BND       blos_1_2_0_1_7
 BV BND       blos_1_2_0_1_8
 BV BND       blos_1_2_0_1_9
 BV BND       blos_1_2_0_1_10
 BV BND       blos_1_2_0_1_11
 BV BND       blos_1_2_0_2_0
 BV BND       blos_1_2_0_2_1
 BV BND       blos_1_2_0_2_2
 BV BND       blos_1_2_0_2_4
 BV BND       blos_1_2_0_2_5
 BV BND       blos_1_2_0_2_6
 BV BND       blos_1_2_0_2_7
 BV BND       blos_1_2_0_2_8
 BV BND       blos_1_2_0_2_9
 BV BND       blos_1_2_0_2_10
 BV BND       blos_1_2_0_2_11
 BV BND       blos_1_2_0_3_0
 BV BND       blos_1_2_0_3_1
 BV BND       blos_1_2_0_3_2
 BV BND       blos_1_2_0_3_4
 BV BND       blos_1_2_0_3_5
 BV BND       blos_1_2_0_3_6
 BV BND       blos_1_2_0_3_7
 BV BND       blos_1_2_0_3_8
 BV BND       blos_1_2_0_3_9
 BV BND       blos_1_2_0_3_10
 BV BND       blos_1_2_0_3_11
 BV BND       blos_0_1_1_0_0
 BV BND       blos_0_1_1_0_1
 BV BND       blos_0_1_1_0_2
 BV BND       blos_0_1_1_0_3
 BV BND       blos_0_1_1_0_11
 BV BND       blos_0_1_1_1_0
 BV BND       blos_0_1_1_1_1
 BV BND       blos_0_1_1_1_2
 BV BND       blos_0_1_1_1_3
 BV BND       blos_0_1_1_1_4
 BV BND       blos_0_1_1_1_11
 BV BND       blos_0_1_1_2_0
 BV BND       blos_0_1_1_2_1
 BV BND       blos_0_1_1_2_2
 BV BND       blos_0_1_1_2_3
 BV BND       blos_0_1_1_2_4
 BV BND       blos_0_1_1_2_11
 BV BND       blos_0_1_1_3_0
 BV BND       blos_0_1_1_3_1
 BV BND       blos_0_1_1_3_2
 BV BND       blos_0_1_1_3_3
 BV BND       blos_0_1_1_3_4
 BV BND       blos_0_1_1_3_11
 BV BND       blos_0_2_1_0_0
 BV BND       blos_0_2_1_0_1
 BV BND       blos_0_2_1_0_2
 BV BND       blos_0_2_1_0_3
 BV BND       blos_0_2_1_0_11
 BV BND       blos_0_2_1_1_0
 BV BND       blos_0_2_1_1_1
 BV BND       blos_0_2_1_1_2
 BV BND       blos_0_2_1_1_3
 BV BND       blos_0_2_1_1_4
 BV BND       blos_0_2_1_1_11
 BV BND       blos_0_2_1_2_0
 BV BND       blos_0_2_1_2_1
 BV BND       blos_0_2_1_2_2
 BV BND       blos_0_2_1_2_3
 BV BND       blos_0_2_1_2_4
 BV BND       blos_0_2_1_2_11
 BV BND       blos_0_2_1_3_0
 BV BND       blos_0_2_1_3_1
 BV BND       blos_0_2_1_3_2
 BV BND       blos_0_2_1_3_3
 BV BND       blos_0_2_1_3_4
 BV BND       blos_0_2_1_3_11
 BV BND       blos_1_2_1_0_0
 BV BND       blos_1_2_1_0_1
 BV BND       blos_1_2_1_0_2
 BV BND       blos_1_2_1_0_3
 BV BND       blos_1_2_1_0_11
 BV BND       blos_1_2_1_1_0
 BV BND       blos_1_2_1_1_1
 BV BND       blos_1_2_1_1_2
 BV BND       blos_1_2_1_1_3
 BV BND       blos_1_2_1_1_4
 BV BND       blos_1_2_1_1_5
 BV BND       blos_1_2_1_1_6
 BV BND       blos_1_2_1_1_7
 BV BND       blos_1_2_1_1_8
 BV BND       blos_1_2_1_1_9
 BV BND       blos_1_2_1_1_10
 BV BND       blos_1_2_1_1_11
 BV BND       blos_1_2_1_2_0
 BV BND       blos_1_2_1_2_1
 BV BND       blos_1_2_1_2_2
 BV BND       blos_1_2_1_2_3
 BV BND       blos_1_2_1_2_4
 BV BND       blos_1_2_1_2_5
 BV BND       blos_1_2_1_2_6
 BV BND       blos_1_2_1_2_7
 BV BND       blos_1_2_1_2_8
 BV BND       blos_1_2_1_2_9
 BV BND       blos_1_2_1_2_10
 BV BND       blos_1_2_1_2_11
 BV BND       blos_1_2_1_3_0
 BV BND       blos_1_2_1_3_1
 BV BND       blos_1_2_1_3_2
 BV BND       blos_1_2_1_3_3
 BV BND       blos_1_2_1_3_4
 BV BND       blos_1_2_1_3_5
 BV BND       blos_1_2_1_3_6
 BV BND       blos_1_2_1_3_7
 BV BND       blos_1_2_1_3_8
 BV BND       blos_1_2_1_3_9
 BV BND       blos_1_2_1_3_10
 BV BND       blos_1_2_1_3_11
 BV BND       blos_0_1_2_0_0
 BV BND       blos_0_1_2_0_1
 BV BND       blos_0_1_2_0_9
 BV BND       blos_0_1_2_0_10
 BV BND       blos_0_1_2_0_11
 BV BND       blos_0_1_2_0_13
 BV BND       blos_0_1_2_1_0
 BV BND       blos_0_1_2_1_1
 BV BND       blos_0_1_2_1_2
 BV BND       blos_0_1_2_1_9
 BV BND       blos_0_1_2_1_10
 BV BND       blos_0_1_2_1_11
 BV BND       blos_0_1_2_1_13
 BV BND       blos_0_1_2_2_0
 BV BND       blos_0_1_2_2_1
 BV BND       blos_0_1_2_2_2
 BV BND       blos_0_1_2_2_9
 BV BND       blos_0_1_2_2_10
 BV BND       blos_0_1_2_2_11
 BV BND       blos_0_1_2_2_13
 BV BND       blos_0_1_2_3_0
 BV BND       blos_0_1_2_3_1
 BV BND       blos_0_1_2_3_2
 BV BND       blos_0_1_2_3_9
 BV BND       blos_0_1_2_3_10
 BV BND       blos_0_1_2_3_11
 BV BND       blos_0_1_2_3_13
 BV BND       blos_0_2_2_0_0
 BV BND       blos_0_2_2_0_9
 BV BND       blos_0_2_2_0_10
 BV BND       blos_0_2_2_0_11
 BV BND       blos_0_2_2_0_13
 BV BND       blos_0_2_2_1_0
 BV BND       blos_0_2_2_1_1
 BV BND       blos_0_2_2_1_2
 BV BND       blos_0_2_2_1_9
 BV BND       blos_0_2_2_1_10
 BV BND       blos_0_2_2_1_11
 BV BND       blos_0_2_2_1_13
 BV BND       blos_0_2_2_2_0
 BV BND       blos_0_2_2_2_1
 BV BND       blos_0_2_2_2_2
 BV BND       blos_0_2_2_2_9
 BV BND       blos_0_2_2_2_10
 BV BND       blos_0_2_2_2_11
 BV BND       blos_0_2_2_2_13
 BV BND       blos_0_2_2_3_0
 BV BND       blos_0_2_2_3_1
 BV BND       blos_0_2_2_3_2
 BV BND       blos_0_2_2_3_9
 BV BND       blos_0_2_2_3_10
 BV BND       blos_0_2_2_3_11
 BV BND       blos_0_2_2_3_13
 BV BND       blos_1_2_2_0_0
 BV BND       blos_1_2_2_0_9
 BV BND       blos_1_2_2_0_10
 BV BND       blos_1_2_2_0_11
 BV BND       blos_1_2_2_0_12
 BV BND       blos_1_2_2_0_13
 BV BND       blos_1_2_2_1_0
 BV BND       blos_1_2_2_1_1
 BV BND       blos_1_2_2_1_2
 BV BND       blos_1_2_2_1_5
 BV BND       blos_1_2_2_1_6
 BV BND       blos_1_2_2_1_7
 BV BND       blos_1_2_2_1_8
 BV BND       blos_1_2_2_1_9
 BV BND       blos_1_2_2_1_10
 BV BND       blos_1_2_2_1_11
 BV BND       blos_1_2_2_1_12
 BV BND       blos_1_2_2_1_13
 BV BND       blos_1_2_2_1_14
 BV BND       blos_1_2_2_1_15
 BV BND       blos_1_2_2_2_0
 BV BND       blos_1_2_2_2_1
 BV BND       blos_1_2_2_2_2
 BV BND       blos_1_2_2_2_5
 BV BND       blos_1_2_2_2_6
 BV BND       blos_1_2_2_2_7
 BV BND       blos_1_2_2_2_8
 BV BND       blos_1_2_2_2_9
 BV BND       blos_1_2_2_2_10
 BV BND       blos_1_2_2_2_11
 BV BND       blos_1_2_2_2_12
 BV BND       blos_1_2_2_2_13
 BV BND       blos_1_2_2_2_14
 BV BND       blos_1_2_2_2_15
 BV BND       blos_1_2_2_3_0
 BV BND       blos_1_2_2_3_1
 BV BND       blos_1_2_2_3_2
 BV BND       blos_1_2_2_3_5
 BV BND       blos_1_2_2_3_6
 BV BND       blos_1_2_2_3_7
 BV BND       blos_1_2_2_3_8
 BV BND       blos_1_2_2_3_9
 BV BND       blos_1_2_2_3_10
 BV BND       blos_1_2_2_3_11
 BV BND       blos_1_2_2_3_12
 BV BND       blos_1_2_2_3_13
 BV BND       blos_1_2_2_3_14
 BV BND       blos_1_2_2_3_15
 BV BND       bfro_0_1_0_0
 BV BND       bfro_0_1_1_0
 BV BND       bfro_0_1_1_1
 BV BND       bfro_0_1_1_2
 BV BND       bfro_0_1_1_3
 BV BND       bfro_0_1_1_4
 BV BND       bfro_0_1_1_5
 BV BND       bfro_0_1_2_0
 BV BND       bfro_0_1_2_1
 BV BND       bfro_0_1_2_2
 BV BND       bfro_0_1_2_3
 BV BND       bfro_0_1_2_4
 BV BND       bfro_0_1_2_5
 BV BND       bfro_0_1_3_0
 BV BND       bfro_0_1_3_1
 BV BND       bfro_0_1_3_2
 BV BND       bfro_0_1_3_3
 BV BND       bfro_0_1_3_4
 BV BND       bfro_0_1_3_5
 BV BND       bseg_1_0_0_0
 BV BND       bseg_1_0_0_3
 BV BND       bseg_1_0_1_0
 BV BND       bseg_1_0_1_1
 BV BND       bseg_1_0_1_3
 BV BND       bseg_1_0_2_0
 BV BND       bseg_1_0_2_1
 BV BND       bseg_1_0_2_3
 BV BND       bseg_1_1_0_1
 BV BND       bseg_1_1_0_2
 BV BND       bseg_1_1_1_0
 BV BND       bseg_1_1_1_1
 BV BND       bseg_1_1_1_2
 BV BND       bseg_1_1_1_3
 BV BND       bseg_1_1_2_0
 BV BND       bseg_1_1_2_1
 BV BND       bseg_1_1_2_2
 BV BND       bseg_1_1_2_3
 BV BND       bseg_1_2_0_0
 BV BND       bseg_1_2_0_1
 BV BND       bseg_1_2_0_2
 BV BND       bseg_1_2_0_3
 BV BND       bseg_1_2_1_0
 BV BND       bseg_1_2_1_1
 BV BND       bseg_1_2_1_2
 BV BND       bseg_1_2_1_3
 BV BND       bseg_1_2_1_4
 BV BND       bseg_1_2_2_0
 BV BND       bseg_1_2_2_1
 BV BND       bseg_1_2_2_2
 BV BND       bseg_1_2_2_3
 BV BND       bseg_1_2_2_4
 BV BND       bseg_2_0_0_0
 BV BND       bseg_2_0_0_3
 BV BND       bseg_2_0_1_0
 BV BND       bseg_2_0_1_1
 BV BND       bseg_2_0_1_3
 BV BND       bseg_2_0_2_0
 BV BND       bseg_2_0_2_1
 BV BND       bseg_2_0_2_3
 BV BND       bseg_2_1_0_1
 BV BND       bseg_2_1_0_2
 BV BND       bseg_2_1_1_0
 BV BND       bseg_2_1_1_1
 BV BND       bseg_2_1_1_2
 BV BND       bseg_2_1_1_3
 BV BND       bseg_2_1_2_0
 BV BND       bseg_2_1_2_1
 BV BND       bseg_2_1_2_2
 BV BND       bseg_2_1_2_3
 BV BND       bseg_2_2_0_0
 BV BND       bseg_2_2_0_1
 BV BND       bseg_2_2_0_2
 BV BND       bseg_2_2_0_3
 BV BND       bseg_2_2_1_0
 BV BND       bseg_2_2_1_1
 BV BND       bseg_2_2_1_2
 BV BND       bseg_2_2_1_3
 BV BND       bseg_2_2_1_4
 BV BND       bseg_2_2_2_0
 BV BND       bseg_2_2_2_1
 BV BND       bseg_2_2_2_2
 BV BND       bseg_2_2_2_3
 BV BND       bseg_2_2_2_4
 BV BND       bsweep_0_1_0_xp
 BV BND       bsweep_0_1_0_yp
 BV BND       bsweep_0_2_0_xp
 BV BND       bsweep_0_2_0_yp
 BV BND       bsweep_1_2_0_xp
 BV BND       bsweep_0_1_1_xp
 BV BND       bsweep_0_1_1_xn
 BV BND       bsweep_0_1_1_yp
 BV BND       bsweep_0_1_1_yn
 BV BND       bsweep_0_2_1_xp
 BV BND       bsweep_0_2_1_xn
 BV BND       bsweep_0_2_1_yp
 BV BND       bsweep_0_2_1_yn
 BV BND       bsweep_1_2_1_xp
 BV BND       bsweep_1_2_1_xn
 BV BND       bsweep_1_2_1_yp
 BV BND       bsweep_1_2_1_yn
 BV BND       bsweep_0_1_2_xp
 BV BND       bsweep_0_1_2_xn
 BV BND       bsweep_0_1_2_yp
 BV BND       bsweep_0_1_2_yn
 BV BND       bsweep_0_2_2_xp
 BV BND       bsweep_0_2_2_xn
 BV BND       bsweep_0_2_2_yp
 BV BND       bsweep_0_2_2_yn
 BV BND       bsweep_1_2_2_xp
 BV BND       bsweep_1_2_2_xn
 BV BND       bsweep_1_2_2_yp
 BV BND       bsweep_1_2_2_yn
 BV BND       wq_0
 BV BND       wq_1
 BV BND       wq_2
 UP BND       wN        3
 BV BND       btar_0_1
 BV BND       btar_0_2
 BV BND       btar_0_3
 BV BND       btar_1_2
 BV BND       btar_1_3
 UP BND       wc_0      8.035650084031463
 UP BND       wc_1      6.460775655451914
 UP BND       west      11.035650084031463
 UP BND       dpsiabs_0_0  1.0471975511965976
 UP BND       dpsiabs_0_1  1.0471975511965976
 UP BND       dpsiabs_0_2  1.0471975511965976
 UP BND       aabs_1_0  0.1
 UP BND       dpsiabs_1_0  1.0471975511965976
 UP BND       aabs_1_1  0.1
 UP BND       dpsiabs_1_1  1.0471975511965976
 UP BND       aabs_1_2  0.1
 UP BND       dpsiabs_1_2  1.0471975511965976
 UP BND       aabs_2_0  0.1
 UP BND       dpsiabs_2_0  1.0471975511965976
 UP BND       aabs_2_1  0.1
 UP BND       dpsiabs_2_1  1.0471975511965976
 UP BND       aabs_2_2  0.1
 UP BND       dpsiabs_2_2  1.0471975511965976
ENDATA
