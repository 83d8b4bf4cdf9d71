#pragma once
// The exact header lines of the imanav dataset CSV files. Writers emit them,
// readers require them verbatim.
#include <string_view>

#include "imanav/nav/io/text_table.hpp"

namespace imanav::nav::io {

inline constexpr const char* kDatasetImuHeader =
    "t_s,gyro_x_rad_s,gyro_y_rad_s,gyro_z_rad_s,accel_x_m_s2,accel_y_m_s2,accel_z_m_s2";

inline constexpr const char* kDatasetGnssHeader =
    "t_s,lat_rad,lon_rad,height_m,vel_e_m_s,vel_n_m_s,vel_u_m_s,"
    "pos_std_e_m,pos_std_n_m,pos_std_u_m,vel_std_e_m_s,vel_std_n_m_s,vel_std_u_m_s,valid,has_velocity";

inline constexpr const char* kDatasetTruthHeader =
    "t_s,q_nb_w,q_nb_x,q_nb_y,q_nb_z,vel_e_m_s,vel_n_m_s,vel_u_m_s,lat_rad,lon_rad,height_m,"
    "f_b_x_m_s2,f_b_y_m_s2,f_b_z_m_s2,w_ib_b_x_rad_s,w_ib_b_y_rad_s,w_ib_b_z_rad_s";

// Throws DataError at the header line unless the table's header is exactly expected.
void requireDatasetHeader(const TextTable& table, std::string_view expected, std::string_view file_kind);

}  // namespace imanav::nav::io
