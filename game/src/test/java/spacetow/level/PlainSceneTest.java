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
}
