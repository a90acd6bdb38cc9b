package reference;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.BodyType;
import crappy.dynamics.SleepSettings;
import crappy.world.Preset;
import crappy.world.World;
import spacetow.bench.BenchScene;
import spacetow.bench.QualityProbe;
import spacetow.bench.SceneBenchmark;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * One standard scene as CRAPPY builds it, made ready for a reference engine: the definitions of its
 * bodies in creation order (what the converters read) and the CRAPPY world itself, which serves as
 * a mirror: after each reference step the dynamic bodies' poses are copied into it, so the scene's
 * own {@link QualityProbe} measures the reference run exactly as it measures CRAPPY's.
 *
 * <p>A CRAPPY world takes in added bodies at its next update, so the world is updated once to list
 * them; the definitions, not that update's state, are what the converters use, and every pose the
 * probe reads is overwritten by the mirror first.
 */
record SceneWorld(BenchScene scene, World mirror, List<BodyDef> defs) {
    /** The scene called {@code name} ({@link SceneBenchmark#scene}), built; an unknown name is rejected naming the known ones. */
    static SceneWorld of(String name) {
        BenchScene scene = SceneBenchmark.scene(name);
        World world = scene.build(SceneBenchmark.config(Preset.FAST, SleepSettings.OFF));
        world.update();
        List<BodyDef> defs = new ArrayList<>();
        for (Body body : world.bodies()) {
            defs.add(body.def());
        }
        return new SceneWorld(scene, world, List.copyOf(defs));
    }

    /** Copies the pose of every dynamic body of {@code reference} into the matching mirror body. */
    void mirror(ReferenceWorld reference) {
        List<Body> bodies = mirror.bodies();
        for (int i = 0; i < bodies.size(); i++) {
            if (bodies.get(i).type() == BodyType.DYNAMIC) {
                bodies.get(i).setTransform(reference.originX(i), reference.originY(i), reference.angle(i));
            }
        }
    }

    /** Total mass of CRAPPY's dynamic bodies. */
    double dynamicMass() {
        double total = 0.0;
        for (Body body : mirror.bodies()) {
            if (body.type() == BodyType.DYNAMIC) {
                total += body.mass();
            }
        }
        return total;
    }

    /** A check line: body counts and total dynamic mass of {@code reference} against this scene's. */
    String check(String engine, ReferenceWorld reference) {
        int dynamic = 0;
        double mass = 0.0;
        for (int i = 0; i < defs.size(); i++) {
            if (defs.get(i).type() == BodyType.DYNAMIC) {
                dynamic++;
                mass += reference.mass(i);
            }
        }
        return String.format(Locale.ROOT, "check engine=%s scene=%s bodies=%d crappy_bodies=%d dynamic=%d"
                + " dynamic_mass=%.6f crappy_dynamic_mass=%.6f", engine, scene.name(), reference.bodyCount(),
                mirror.bodies().size(), dynamic, mass, dynamicMass());
    }
}
