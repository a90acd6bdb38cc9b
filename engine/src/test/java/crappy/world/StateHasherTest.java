package crappy.world;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The tabulated hasher must give exactly {@link StateHash#of} for any body list, as it changes. */
class StateHasherTest {
    @Test
    void tabulatedRunsHashExactlyLikeThePlainLoop() {
        World world = new World(WorldConfig.DEFAULT.withIterations(5));
        List<Body> walls = new ArrayList<>();
        for (int k = 0; k < 30; k++) {
            walls.add(world.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(k, -0.01 * k), new Vec2(k + 1, 0.3), 0.5))));
        }
        world.addBody(BodyDef.dynamic(CircleShape.of(0.3)).withPosition(3, 2).withVelocity(1, 0));
        for (int k = 0; k < 12; k++) {
            world.addBody(BodyDef.staticBody(CircleShape.of(0.2)).withPosition(-2 - k, 5 + 0.1 * k));
        }
        world.addBody(BodyDef.dynamic(CircleShape.of(0.3)).withPosition(6, 4).withAngularVelocity(2));
        StateHasher hasher = new StateHasher();
        for (int u = 0; u < 60; u++) {
            if (u == 20) {
                world.removeBody(walls.get(10));
            }
            if (u == 40) {
                world.addBody(BodyDef.staticBody(CircleShape.of(0.2)).withPosition(-40, 0));
            }
            world.update();
            assertEquals(StateHash.hex(StateHash.of(world.updateCount(), world.bodies())),
                    StateHash.hex(hasher.hash(world.updateCount(), world.bodies())), "update " + (u + 1));
            assertEquals(world.stateHash(), StateHash.of(world.updateCount(), world.bodies()), "world hash, update " + (u + 1));
        }
    }
}
