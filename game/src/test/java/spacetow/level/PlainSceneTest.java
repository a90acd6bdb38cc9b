package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.world.World;
import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** A plain engine scene (no game rules) loads from its file and runs. */
class PlainSceneTest {
    static Path fixture(String name) {
        return Path.of(System.getProperty("spacetow.repo.root", ".."), "fixtures", "scenes", name);
    }

    @Test
    void pendulumSceneLoadsAndSwings() throws IOException {
        SceneDef scene = SceneFiles.readScene(fixture("pendulum.json"));
        SceneBuilder.BuiltScene built = SceneBuilder.build(scene);
        World world = built.world();
        assertEquals(4, built.bodies().size());
        assertEquals(1, built.connectors().size());
        Body pivot = built.named().get("pivot");
        Body bob = built.named().get("bob");
        for (int i = 0; i < 100; i++) {
            world.update();
        }
        assertEquals(100, world.updateCount());
        assertEquals(4, world.bodies().size());
        // Released level with the pivot, the bob has swung down: after 2 s (about 0.7 of a period
        // of a 2 m pendulum) it is well below the pivot.
        assertTrue(bob.position().y() < pivot.position().y() - 0.5, "bob at " + bob.position());
        // k = 20000 against a 0.39 kg bob: stretch under at most ~3 g is about 6e-4 m, so the
        // length stays within 0.1% of 2.
        assertEquals(2.0, bob.position().distance(pivot.position()), 2e-3);
        for (Body body : world.bodies()) {
            assertTrue(body.position().isFinite() && body.velocity().isFinite(), body.toString());
        }
    }

    @Test
    void bodiesGetIdsInFileOrder() throws IOException {
        SceneBuilder.BuiltScene built = SceneBuilder.build(SceneFiles.readScene(fixture("pendulum.json")));
        for (int i = 1; i < built.bodies().size(); i++) {
            assertTrue(built.bodies().get(i - 1).id() < built.bodies().get(i).id());
        }
        assertEquals(built.bodies().get(1), built.named().get("bob"));
    }

    @Test
    void boxSettlesOnTheFloorAndThePendulumKeepsItsEnergy() throws IOException {
        SceneBuilder.BuiltScene built = SceneBuilder.build(SceneFiles.readScene(fixture("pendulum.json")));
        Body box = built.named().get("box");
        Body bob = built.named().get("bob");
        double highest = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < 500; i++) {
            built.world().update();
            if (i >= 100) {
                highest = Math.max(highest, bob.position().y());
            }
        }
        // Resting on its long face: centre half its height (0.3) above the floor, give or take the
        // contact solver's penetration slop (a few thousandths), and level.
        assertEquals(0.3, box.position().y(), 0.01);
        assertEquals(0.0, box.angle(), 1e-3);
        assertEquals(0.0, box.velocity().length(), 1e-9);
        // Released at rest level with the pivot (y = 5), the bob swings back up to that height:
        // within 1% of the 2-unit drop, as the stiff connector conserves energy.
        assertEquals(5.0, highest, 0.02);
    }
}
