package spacetow.trace;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;

import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.SoftStep;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.world.WorldConfig;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.Map;
import java.util.function.Consumer;
import spacetow.level.EngineDefs;
import spacetow.level.EnumNames;
import spacetow.level.LevelCatalog;
import spacetow.level.LevelDef;
import spacetow.level.OldSpelling;
import spacetow.level.SceneDef;
import spacetow.level.SceneFiles;

/**
 * Builds the {@link RunInfo} of a recording: a shipped level with an input script, or a scene
 * file, each with optional configuration overrides ({@code key=value}: gravityX, gravityY,
 * deltaT, iterations, substeps, integrator, the contact settings velocityPasses,
 * positionPasses, impulseTiming, the soft step's softStep, contactHertz, contactDampingRatio,
 * pushOutSpeed, relax, and the sleep settings sleep, sleepLinearTolerance, sleepAngularTolerance,
 * timeToSleep).
 */
public final class Runs {
    private static final String LEVEL_DIRECTORY = "spacetow/levels/";

    /** The keys {@link #override} knows, as its error lists them. */
    private static final String KEYS = "gravityX, gravityY, deltaT, iterations, substeps, integrator, velocityPasses,"
            + " positionPasses, impulseTiming, softStep, contactHertz, contactDampingRatio, pushOutSpeed, relax, sleep,"
            + " sleepLinearTolerance, sleepAngularTolerance, timeToSleep";

    /**
     * The debris seed of a level run when none is given: the goldens' (the fixture scripts are
     * designed with it), so {@code record} without {@code --seed} diffs clean against a golden.
     */
    public static final long DEFAULT_SEED = 1;

    private Runs() {
    }

    /**
     * Shipped level {@code number} (1-based) played from an input script; {@code inputName} (the
     * script's file name, without directories, so the metadata does not depend on where it was
     * run from) and the hash of {@code scriptText} go into the metadata.
     */
    public static RunInfo level(int number, String inputName, String scriptText, Map<String, String> overrides,
            long seed) {
        LevelCatalog catalog = LevelCatalog.shipped();
        LevelDef level = catalog.level(number - 1);
        String file = level.id() + ".json";
        String text = resource(LEVEL_DIRECTORY + file);
        WorldConfig config = override(EngineDefs.worldConfig(level.scene().world()), overrides);
        return new RunInfo("game", file, text, config, seed, inputName, Sha256.hex(scriptText));
    }

    /**
     * A level file of the documented format (docs/level-design.md), named {@code file} (its name
     * without directories), played from an input script as {@link #level} plays a shipped one; a
     * file that does not parse is a FormatException with its line and column.
     */
    public static RunInfo levelFile(String file, String text, String inputName, String scriptText,
            Map<String, String> overrides, long seed) {
        return levelFile(file, text, inputName, scriptText, overrides, seed, notice -> {
        });
    }

    /** As {@link #levelFile(String, String, String, String, Map, long)}, telling {@code oldSpellings} of each value spelt as it used to be. */
    public static RunInfo levelFile(String file, String text, String inputName, String scriptText,
            Map<String, String> overrides, long seed, Consumer<OldSpelling> oldSpellings) {
        LevelDef level = SceneFiles.parseLevel(file, text, oldSpellings);
        WorldConfig config = override(EngineDefs.worldConfig(level.scene().world()), overrides);
        return new RunInfo("game", file, text, config, seed, inputName, Sha256.hex(scriptText));
    }

    /**
     * The text of shipped level {@code number} with its {@code game.debris} object replaced by
     * {@code maxPieces} and {@code lifetime}, as a level file of its own (for benchmarks that vary
     * the debris rules and record what they ran).
     */
    public static String withDebris(int number, int maxPieces, double lifetime) {
        LevelDef level = LevelCatalog.shipped().level(number - 1);
        ObjectMapper mapper = new ObjectMapper();
        try {
            ObjectNode root = (ObjectNode) mapper.readTree(resource(LEVEL_DIRECTORY + level.id() + ".json"));
            ObjectNode debris = ((ObjectNode) root.get("game")).putObject("debris");
            debris.put("maxPieces", maxPieces);
            debris.put("lifetime", lifetime);
            return mapper.writerWithDefaultPrettyPrinter().writeValueAsString(root) + "\n";
        } catch (IOException e) {
            throw new java.io.UncheckedIOException("cannot rewrite level resource " + level.id() + ".json", e);
        }
    }

    /** A plain scene file's text; {@code file} is its name. */
    public static RunInfo scene(String file, String text, Map<String, String> overrides) {
        return scene(file, text, overrides, notice -> {
        });
    }

    /** As {@link #scene(String, String, Map)}, telling {@code oldSpellings} of each value spelt as it used to be. */
    public static RunInfo scene(String file, String text, Map<String, String> overrides,
            Consumer<OldSpelling> oldSpellings) {
        SceneDef scene = SceneFiles.parseScene(file, text, oldSpellings);
        WorldConfig config = override(EngineDefs.worldConfig(scene.world()), overrides);
        return new RunInfo("scene", file, text, config, 0, "none", "");
    }

    /** {@code config} with each {@code key=value} of {@code overrides} applied, in key order. */
    public static WorldConfig override(WorldConfig config, Map<String, String> overrides) {
        WorldConfig result = config;
        for (Map.Entry<String, String> entry : new java.util.TreeMap<>(overrides).entrySet()) {
            result = apply(result, entry.getKey(), entry.getValue());
        }
        return result;
    }

    private static WorldConfig apply(WorldConfig config, String key, String value) {
        try {
            return switch (key) {
                case "gravityX" -> config.withGravity(number(key, value), config.gravity().y());
                case "gravityY" -> config.withGravity(config.gravity().x(), number(key, value));
                case "deltaT" -> config.withDeltaT(number(key, value));
                case "iterations" -> config.withIterations(integer(key, value));
                case "substeps" -> config.withSubsteps(integer(key, value));
                case "integrator" -> config.withIntegrator(integrator(value));
                case "velocityPasses" -> config.withContacts(config.contacts().withVelocityPasses(integer(key, value)));
                case "positionPasses" -> config.withContacts(config.contacts().withPositionPasses(integer(key, value)));
                case "impulseTiming" -> config.withContacts(config.contacts().withTiming(timing(value)));
                case "softStep" -> withSoftStep(config, config.contacts().softStep().withEnabled(bool(key, value)));
                case "contactHertz" -> withSoftStep(config, config.contacts().softStep().withContactHertz(number(key, value)));
                case "contactDampingRatio" -> withSoftStep(config,
                        config.contacts().softStep().withDampingRatio(number(key, value)));
                case "pushOutSpeed" -> withSoftStep(config, config.contacts().softStep().withPushOutSpeed(number(key, value)));
                case "relax" -> withSoftStep(config, config.contacts().softStep().withRelax(bool(key, value)));
                case "sleep" -> config.withSleep(config.sleep().withEnabled(bool(key, value)));
                case "sleepLinearTolerance" -> config.withSleep(new SleepSettings(config.sleep().enabled(),
                        number(key, value), config.sleep().angularTolerance(), config.sleep().timeToSleep()));
                case "sleepAngularTolerance" -> config.withSleep(new SleepSettings(config.sleep().enabled(),
                        config.sleep().linearTolerance(), number(key, value), config.sleep().timeToSleep()));
                case "timeToSleep" -> config.withSleep(new SleepSettings(config.sleep().enabled(),
                        config.sleep().linearTolerance(), config.sleep().angularTolerance(), number(key, value)));
                default -> throw new IllegalArgumentException("config key must be one of " + KEYS + " but was '"
                        + key + "'");
            };
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("--config " + key + "=" + value + ": " + e.getMessage(), e);
        }
    }

    private static WorldConfig withSoftStep(WorldConfig config, SoftStep soft) {
        return config.withContacts(config.contacts().withSoftStep(soft));
    }

    private static double number(String key, String value) {
        try {
            return Double.parseDouble(value);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(key + " must be a number but was '" + value + "'");
        }
    }

    /** Exactly {@code true} or {@code false}, as JSON and scene files write them; anything else is a typo. */
    private static boolean bool(String key, String value) {
        return switch (value) {
            case "true" -> true;
            case "false" -> false;
            default -> throw new IllegalArgumentException(key + " must be true or false but was '" + value + "'");
        };
    }

    private static int integer(String key, String value) {
        try {
            return Integer.parseInt(value);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(key + " must be an integer but was '" + value + "'");
        }
    }

    /** An integrator in kebab-case ({@code rk4}, {@code semi-implicit-euler}) or an older spelling ({@link EnumNames}). */
    private static Integrator integrator(String value) {
        Integrator integrator = EnumNames.parse(Integrator.class, value);
        if (integrator == null) {
            throw new IllegalArgumentException("integrator must be one of " + EnumNames.names(Integrator.class)
                    + " but was '" + value + "'");
        }
        return integrator;
    }

    /** An impulse timing in kebab-case ({@code this-iteration}) or an older spelling ({@code THIS_ITERATION}, {@code thisIteration}). */
    private static ImpulseTiming timing(String value) {
        ImpulseTiming timing = EnumNames.parse(ImpulseTiming.class, value);
        if (timing == null) {
            throw new IllegalArgumentException("impulseTiming must be one of " + EnumNames.names(ImpulseTiming.class)
                    + " but was '" + value + "'");
        }
        return timing;
    }

    private static String resource(String name) {
        try (InputStream in = Runs.class.getClassLoader().getResourceAsStream(name)) {
            if (in == null) {
                throw new IllegalStateException("level resource " + name + " is missing from the class path");
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new java.io.UncheckedIOException("cannot read level resource " + name, e);
        }
    }
}
