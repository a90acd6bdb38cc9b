package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.geometry.CircleShape;
import crappy.math.DMath;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * A damped mass on a connector: m·ü + c·u̇ + k·u = 0 decays as e^(-γt) with γ = c/(2m). Without
 * gravity, along x, at the default configuration.
 *
 * <p>Peaks are located by a parabola through the three samples around each maximum (samples are
 * 20 ms apart, 1/50 of a period, so the parabola's error in peak height is below 1e-5 relative),
 * then γ is the least-squares slope of ln(peak) against time over 20 periods (ln-amplitude falls by
 * 2). Within 2% of c/(2m) (the requirement); integrator error at h = 1e-4 is far below that.
 */
class DampedOscillatorTest {
    private static final double MASS = 1.0;
    private static final double K = 4 * DMath.PI * DMath.PI;
    private static final double DAMPING = 0.2;
    private static final double NATURAL = 2.0;

    @Test
    void amplitudeDecaysAtCOverTwoM() {
        WorldConfig config = WorldConfig.DEFAULT.withGravity(0.0, 0.0);
        World world = new World(config);
        Body anchor = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)));
        Body bob = world.addBody(BodyDef.dynamic(Scenes.discOfMass(MASS)).withPosition(NATURAL + 0.5, 0.0));
        world.addConnector(ConnectorDef.between(anchor, bob, K).withNaturalLength(NATURAL).withDamping(DAMPING));
        int updates = (int) Math.round(20.0 / config.deltaT());
        double[] u = new double[updates];
        for (int i = 0; i < updates; i++) {
            world.update();
            u[i] = bob.positionX() - NATURAL;
        }
        List<double[]> peaks = new ArrayList<>();
        for (int i = 1; i + 1 < updates; i++) {
            if (u[i] > u[i - 1] && u[i] >= u[i + 1] && u[i] > 0) {
                double curvature = u[i - 1] - 2 * u[i] + u[i + 1];
                double offset = 0.5 * (u[i - 1] - u[i + 1]) / curvature;
                double height = u[i] - 0.25 * (u[i - 1] - u[i + 1]) * offset;
                double t = (i + 1 + offset) * config.deltaT();
                peaks.add(new double[] {t, DMath.log(height)});
            }
        }
        double gamma = -slope(peaks);
        double expected = DAMPING / (2 * MASS);
        System.out.printf("damped oscillator: decay rate %.6f /s from %d peaks, expected %.6f%n", gamma, peaks.size(),
                expected);
        assertEquals(expected, gamma, 0.02 * expected);
    }

    private static double slope(List<double[]> points) {
        double n = points.size();
        double sx = 0;
        double sy = 0;
        double sxx = 0;
        double sxy = 0;
        for (double[] p : points) {
            sx += p[0];
            sy += p[1];
            sxx += p[0] * p[0];
            sxy += p[0] * p[1];
        }
        return (n * sxy - sx * sy) / (n * sxx - sx * sx);
    }
}
