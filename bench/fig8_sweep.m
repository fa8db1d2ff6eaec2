## fig8_sweep.m -- the Figure 8 sweep of SAE 880643 in GNU Octave with the
## control package, written the way a vehicle-dynamics lab would: build the
## state-space model (7) with ss(), take its step response with step() and
## its steady state with dcgain(), and read the 90% response times off the
## sampled response.
##
## The car is Table 1 (no compliance) at 25 m/s.  Three laws: front steer
## only (k = 0), Sano's zero sideslip (1), and the Honda amplitude law
## (rear angle against front angle through the published knots, a monotone
## piecewise cubic, k = rear/front at the step amplitude), each at 400 front
## steer amplitudes from 0.1 to 4 deg.
##
## Run: octave-cli --no-init-file --quiet bench/fig8_sweep.m [DT]
##
## Output, one row per law and amplitude after a '#' header:
##	law df[deg] k[-] t90_r[s] t90_Ay[s] r_ss[deg/s] Ay_ss[m/s^2]
## The time spent in the sweep itself goes to stderr.
##
## The response is sampled every DT seconds over 2.5 s, 1 ms unless given:
## the same 2501 samples that steerlab draws.  step() discretises the model
## exactly with a zero-order hold, so the samples carry no integration
## error, and the 90% crossing is placed by linear interpolation between
## the two samples around it.  On Table 1 that interpolation is off by
## under 1 us at DT = 1 ms and under 0.1 ms at DT = 10 ms; step()'s own
## default grid (30 ms here) is off by up to 0.7 ms.

1;	# a script file, not a function file

## First time y reaches 90% of yss, interpolated between samples; 0 if it
## starts there, NaN if it never does within the window.
function t90 = resp_t90 (t, y, yss)
  lev = 0.9 * yss;
  s = sign (yss);
  if (s * y(1) >= s * lev)
    t90 = 0;
    return;
  endif
  i = find (s * y >= s * lev, 1);
  if (isempty (i))
    t90 = NaN;
    return;
  endif
  t90 = t(i-1) + (lev - y(i-1)) / (y(i) - y(i-1)) * (t(i) - t(i-1));
endfunction

pkg load control

## Table 1.
M = 1360;	# mass [kg]
a = 1.113;	# cg to front axle [m]
b = 1.427;	# cg to rear axle [m]
I = 2500;	# yaw moment of inertia [kg m^2]
Caf = 61170;	# front axle cornering stiffness [N/rad]
Car = 76470;	# rear axle cornering stiffness [N/rad]
L = a + b;	# wheelbase [m]
u = 25;		# forward speed [m/s]

## The Honda law: front angle [deg] -> rear angle [deg].  Steering left or
## right is the same law, so the table is odd in the front angle: mirrored
## through the origin, pchip's slope at 0 is the 0.55 of the first knot
## (k about 0.55 at small angles, as the paper says), where a table that
## starts at 0 would get pchip's one-sided end slope (k -> 0.6).
honda_f = [0 1 2 3 4 6 8 10 12 16 20 25 30];
honda_r = [0 0.55 1.0 1.3 1.45 1.5 1.2 0.6 0 -1.4 -2.8 -4.3 -5.3];
honda_f = [-fliplr(honda_f(2:end)), honda_f];
honda_r = [-fliplr(honda_r(2:end)), honda_r];

## Sano's zero-sideslip ratio (1), no compliance.
k_zs = (-b + M * a * u^2 / (Car * L)) / (a + M * b * u^2 / (Caf * L));

## (7) as dx/dt = A x + B delta_f with x = [beta; r] and delta_r = k delta_f.
A = [-(Caf + Car) / (M * u), -1 - (a * Caf - b * Car) / (M * u^2);
     -(a * Caf - b * Car) / I, -(a^2 * Caf + b^2 * Car) / (I * u)];
Bf = [Caf / (M * u); a * Caf / I];
Br = [Car / (M * u); -b * Car / I];

dt = 0.001;
if (numel (argv ()) >= 1)
  dt = str2double (argv (){1});
  if (! (dt > 0 && dt <= 0.1))
    error ("fig8_sweep: DT must be a time step in s, > 0 and <= 0.1 (got %s)",
           argv (){1});
  endif
endif
t = (0:dt:2.5)';
df_deg = linspace (0.1, 4, 400);
laws = {"front", "zs", "honda"};

printf ("# law df[deg] k[-] t90_r[s] t90_Ay[s] r_ss[deg/s] Ay_ss[m/s^2]\n");
tic;
for j = 1:numel (laws)
  for i = 1:numel (df_deg)
    dfd = df_deg(i);
    switch (laws{j})
      case "front"
        k = 0;
      case "zs"
        k = k_zs;
      case "honda"
        k = pchip (honda_f, honda_r, dfd) / dfd;
    endswitch
    B = Bf + k * Br;
    ## Outputs r and Ay = u (dbeta/dt + r).
    C = [0, 1; u * A(1,:) + [0, u]];
    D = [0; u * B(1)];
    sys = ss (A, B, C, D);
    df = dfd * pi / 180;
    y = df * step (sys, t);
    yss = df * dcgain (sys);
    t90r = resp_t90 (t, y(:,1), yss(1));
    t90a = resp_t90 (t, y(:,2), yss(2));
    printf ("%s %.6f %.6f %.6f %.6f %.6f %.6f\n", laws{j}, dfd, k,
            t90r, t90a, yss(1) * 180 / pi, yss(2));
  endfor
endfor
fprintf (stderr, "octave: sweep of %d step responses at %d samples in %.3f s\n",
         numel (laws) * numel (df_deg), numel (t), toc);
