package crappy.simulation;

import crappy.dynamics.Integrator;
import crappy.geometry.CircleShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.WorldConfig;

/** Shared helpers for the scenario tests. */
final class Scenes {
    private Scenes() {
    }

    /** Radius of a disc of density 1 with mass {@code mass}: m = πr². */
    static CircleShape discOfMass(double mass) {
        return CircleShape.of(Math.sqrt(mass / DMath.PI));
    }

    /** One iteration of one sub-step per update: the sub-step equals deltaT, for step-size studies. */
    static WorldConfig coarse(Integrator integrator, double deltaT, double gx, double gy) {
        return new WorldConfig(new Vec2(gx, gy), deltaT, 1, 1, integrator);
    }
}
