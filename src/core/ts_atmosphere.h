/* ts_atmosphere.h: ISA troposphere with a temperature deviation (ICAO Doc 7488).
 * Pressure follows the standard pressure-altitude law; the deviation changes temperature and hence
 * density and the speed of sound, as it does for a hot or cold day at a given airport. */
#ifndef TS_ATMOSPHERE_H
#define TS_ATMOSPHERE_H

#define TS_ISA_T0 288.15      /* [K] sea-level temperature */
#define TS_ISA_P0 101325.0    /* [Pa] sea-level pressure */
#define TS_ISA_LAPSE 0.0065   /* [K/m] troposphere temperature lapse rate */
#define TS_ISA_R 287.05287    /* [J/(kg K)] specific gas constant of dry air */
#define TS_ISA_GAMMA 1.4

typedef struct ts_atmosphere {
  double temperature;  /* [K] */
  double pressure;     /* [Pa] */
  double density;      /* [kg/m^3] */
  double sound_speed;  /* [m/s] */
} ts_atmosphere;

/* Conditions at geopotential altitude h [m] (valid below 11 km) and ISA deviation dT [K]. */
ts_atmosphere ts_atmosphere_at(double h, double dT);

#endif
