package crappy.simulation;

import static crappy.simulation.ConservedQuantities.kineticEnergy;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.geometry.PolygonShape;
import crappy.world.Preset;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Restitution over a two-point manifold, at every preset (deltaT 0.02 s, gravity (0, -9.81)).
 *
 * <p>A 1 × 0.5 box dropped flat from h = 1 m (its bottom) onto a static floor with restitution e
 * rises to e²·h. The figure is the energy apex y + vy²/(2g) two updates after it starts to rise:
 * the presets integrate with RK4, exact in free flight, so it is the apex itself without the
 * sampling error of the update boundaries. Tolerance 1% of e²h (the figure asked for); the
 * known error is the rebound speed's, worked out for the constant gravity between the gap where
 * the contact was found and the floor (ImpactPasses), which is exact up to rounding.
 *
 * <p>The drop is symmetric: both corners meet the floor with the same velocity and arm, so their
 * impulses are equal and the box must not turn. |ω| ≤ 1e-9 rad/s allows for rounding only
 * (a 1e-9 rad/s spin turns the box by 2e-11 rad over the bounce); the floor has friction 0.5,
 * which a symmetric bounce must not use either.
 *
 * <p>Without gravity a box hitting the floor flat and two boxes meeting face to face with e = 1
 * keep their kinetic energy: both points reverse their normal velocity, and an impulse x with
 * K·x = −2·vn changes the energy by x·vn + ½·x·K·x = 0. Tolerance 0.5% (the figure asked for).
 */
class FaceRestitutionTest {
    private static final double G = 9.81;
    private static final double DROP = 1.0;
    private static final double HALF_WIDTH = 0.5;
    private static final double HALF_HEIGHT = 0.25;

    static Stream<Arguments> drops() {
        List<Arguments> out = new ArrayList<>();
        for (Preset preset : Preset.values()) {
            for (double e : new double[] {0.25, 0.5, 0.8, 1.0}) {
                out.add(Arguments.of(preset, e));
            }
        }
        return out.stream();
    }

    @ParameterizedTest(name = "{0} e={1}")
    @MethodSource("drops")
    void flatBoxBouncesToESquaredHWithoutSpin(Preset preset, double e) {
        World world = new World(preset.config());
        ContactScenes.floor(world, 5, 0.5, 0.0);
        Body box = ContactScenes.dynamic(world, PolygonShape.box(HALF_WIDTH, HALF_HEIGHT), 0, DROP + HALF_HEIGHT,
                0.5, e);
        double spin = 0;
        int rising = -1;
        double apex = Double.NaN;
        for (int u = 0; u < 200 && Double.isNaN(apex); u++) {
            world.update();
            spin = Math.max(spin, Math.abs(box.angularVelocity()));
            double vy = box.velocity().y();
            if (rising < 0 && vy > 0) {
                rising = u;
            }
            if (rising >= 0 && u == rising + 2) {
                apex = box.centerOfMass().y() - HALF_HEIGHT + vy * vy / (2 * G);
            }
        }
        double error = (apex - e * e * DROP) / (e * e * DROP);
        System.out.printf("face drop %s e=%.2f: apex %.6f (e²h %.6f, %+.4f%%), |ω| ≤ %.2e%n", preset.label(), e,
                apex, e * e * DROP, 100 * error, spin);
        assertTrue(Math.abs(error) <= 0.01, preset.label() + " e=" + e + ": apex " + apex);
        assertTrue(spin <= 1e-9, preset.label() + " e=" + e + ": spin " + spin);
    }

    @ParameterizedTest
    @EnumSource(Preset.class)
    void flatBoxHittingTheFloorElasticallyKeepsItsEnergy(Preset preset) {
        World world = new World(preset.config().withGravity(0, 0));
        ContactScenes.floor(world, 5, 0.0, 0.0);
        Body box = ContactScenes.dynamic(world, PolygonShape.box(HALF_WIDTH, HALF_HEIGHT), 0, 0.6, 0.0, 1.0);
        box.setVelocity(0, -2);
        double before = kineticEnergy(List.of(box));
        ConservedQuantities.run(world, 50);
        double ratio = kineticEnergy(List.of(box)) / before;
        System.out.printf("face floor e=1 %s: vy %.9f, energy ratio %.9f, ω %.2e%n", preset.label(),
                box.velocity().y(), ratio, box.angularVelocity());
        assertTrue(box.velocity().y() > 0 && Math.abs(ratio - 1) <= 0.005, preset.label() + ": ratio " + ratio);
    }

    @ParameterizedTest
    @EnumSource(Preset.class)
    void boxesMeetingFaceToFaceElasticallyKeepTheirEnergy(Preset preset) {
        World world = new World(preset.config().withGravity(0, 0));
        Body left = ConservedQuantities.body(world, PolygonShape.box(HALF_WIDTH, HALF_HEIGHT), -1, 0, 2, 0, 1, 1, 0);
        Body right = ConservedQuantities.body(world, PolygonShape.box(HALF_WIDTH, HALF_HEIGHT), 1, 0, -1, 0, 2, 1, 0);
        List<Body> bodies = List.of(left, right);
        double before = kineticEnergy(bodies);
        ConservedQuantities.run(world, 50);
        double ratio = kineticEnergy(bodies) / before;
        System.out.printf("face to face e=1 %s: v %.9f %.9f, energy ratio %.9f%n", preset.label(),
                left.velocity().x(), right.velocity().x(), ratio);
        assertTrue(left.velocity().x() < 0 && Math.abs(ratio - 1) <= 0.005, preset.label() + ": ratio " + ratio);
    }
}
