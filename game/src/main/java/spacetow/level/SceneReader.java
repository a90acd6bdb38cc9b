package spacetow.level;

import java.util.List;
import java.util.Optional;
import java.util.function.Consumer;
import spacetow.input.Echo;
import spacetow.input.FormatException;

/**
 * Turns a scene or level file into a checked {@link SceneDef} or {@link LevelDef}
 * ({@code docs/scene-format.md}): parses it ({@link NodeParser}), its bodies streamed into their
 * definitions as they are read ({@link StreamedBodies}) and the rest into a located tree, then
 * reads the top level in a fixed order (format, version, name, world, bodies, connectors, joints,
 * accuracy, and for a level its game). Writes definitions whose every value has been range-checked,
 * so that building engine objects from them cannot fail. Any mistake becomes a
 * {@link FormatException} at the offending value: file, line, column, value and expectation.
 */
final class SceneReader {
    static final String SCENE_FORMAT = "crappy-scene";
    static final String LEVEL_FORMAT = "spacetow-level";
    static final int VERSION = 1;

    private final JsonSource source;
    private final Consumer<OldSpelling> oldSpellings;
    private final StreamedBodies bodies;

    /** A reader of {@code file}'s {@code text} that tells {@code oldSpellings} of every value spelt as it used to be. */
    SceneReader(String file, String text, Consumer<OldSpelling> oldSpellings) {
        this.source = new JsonSource(file, text);
        this.oldSpellings = oldSpellings;
        this.bodies = new StreamedBodies(source);
    }

    /** A plain scene from the file's text; a level file is accepted too, and its game part ignored. */
    SceneDef scene() {
        Fields top = parse();
        String format = header(top);
        SceneDef scene = sceneParts(top);
        if (format.equals(LEVEL_FORMAT)) {
            top.optional("game");
        }
        top.finish();
        return scene;
    }

    /** A level from the file's text: the scene parts plus the required {@code game} object. */
    LevelDef level(String id) {
        Fields top = parse();
        String format = header(top);
        if (!format.equals(LEVEL_FORMAT)) {
            throw top.fail("format", "format must be " + Echo.quote(LEVEL_FORMAT) + " for a level but was " + Echo.quote(format));
        }
        SceneDef scene = sceneParts(top);
        Fields game = top.object("game");
        top.finish();
        return GameReader.level(id, scene, game);
    }

    /** Either kind of file, read as what its format says: a level's game part is checked too. */
    SceneFiles.Checked file(String id) {
        Fields top = parse();
        String format = header(top);
        SceneDef scene = sceneParts(top);
        if (!format.equals(LEVEL_FORMAT)) {
            top.finish();
            return new SceneFiles.Checked("scene", scene);
        }
        Fields game = top.object("game");
        top.finish();
        GameReader.level(id, scene, game);
        return new SceneFiles.Checked("level", scene);
    }

    /** The file's top level, its bodies already read into {@link #bodies}; one reader reads its text once. */
    private Fields parse() {
        return Fields.top(source, new NodeParser(source, StreamedBodies.FIELD, bodies).parse());
    }

    private String header(Fields top) {
        String format = top.string("format");
        if (!format.equals(SCENE_FORMAT) && !format.equals(LEVEL_FORMAT)) {
            throw top.fail("format", "format must be " + Echo.quote(SCENE_FORMAT) + " or " + Echo.quote(LEVEL_FORMAT) + " but was "
                    + Echo.quote(format));
        }
        int version = top.integer("version", Integer.MIN_VALUE, Integer.MAX_VALUE);
        if (version != VERSION) {
            throw top.fail("version", "version must be " + VERSION + " but was " + version);
        }
        top.string("description", "");
        return format;
    }

    private SceneDef sceneParts(Fields top) {
        String name = top.string("name");
        WorldDef world = top.has("world") ? new WorldReader(oldSpellings).world(top.object("world")) : WorldDef.DEFAULT;
        List<BodyDef> bodyDefs = bodies.read(top);
        ConnectorReader connectors = new ConnectorReader(bodies.byName(), oldSpellings);
        List<ConnectorDef> connectorDefs = top.list("connectors", false, e -> connectors.connector(e.object()));
        JointReader joints = new JointReader(connectors::bodyRef);
        List<JointDef> jointDefs = top.list("joints", false, e -> joints.joint(e.object(), bodies.byName()));
        Optional<AccuracyDef> accuracy = top.has("accuracy") ? Optional.of(accuracy(top.object("accuracy")))
                : Optional.empty();
        return new SceneDef(name, world, bodyDefs, connectorDefs, jointDefs, accuracy);
    }

    /** The accuracy the scene needs: at least one of the two bounds, each a positive number. */
    private AccuracyDef accuracy(Fields f) {
        double position = f.number("position", Double.POSITIVE_INFINITY, Bound.positive());
        double energy = f.number("energy", Double.POSITIVE_INFINITY, Bound.positive());
        f.finish();
        if (!f.has("position") && !f.has("energy")) {
            throw f.fail(f.path() + " must state position, energy or both but was empty");
        }
        return new AccuracyDef(position, energy);
    }
}
