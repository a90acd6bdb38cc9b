package spacetow.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import crappy.dynamics.ContactSettings;
import crappy.dynamics.SoftStep;
import crappy.world.Preset;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.level.EnumNames;
import spacetow.mcap.Compression;
import spacetow.trace.DoubleBits;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.RunInfo;
import spacetow.trace.TraceFormat;

/** Options shared by {@code record} and {@code sim}: world configuration overrides and how to record. */
final class RecordingOptionsMixin {
    @Spec(Spec.Target.MIXEE)
    CommandSpec spec;

    @Option(names = "--preset", paramLabel = PresetNames.LABELS,
            description = "Solver settings from the speed-versus-accuracy study (docs/accuracy.md): iterations,"
                    + " sub-steps, integrator and contact settings; the scene keeps its gravity and deltaT."
                    + " --config entries win.")
    String preset;

    @Option(names = "--config", paramLabel = "KEY=VALUE",
            description = "Override the world configuration: gravityX, gravityY, deltaT, iterations, substeps, integrator,"
                    + " velocityPasses, positionPasses, impulseTiming (next-iteration or this-iteration),"
                    + " softStep (true or false), contactHertz (Hz, > 0), contactDampingRatio (>= 0), pushOutSpeed"
                    + " (m/s, > 0), relax (true or false),"
                    + " sleep (true or false), sleepLinearTolerance (m/s, >= 0), sleepAngularTolerance (rad/s, >= 0),"
                    + " timeToSleep (s, > 0). Repeatable.")
    Map<String, String> config = new LinkedHashMap<>();

    private OldSpellingNotices oldSpellings;

    /**
     * The configuration overrides to record with: the preset's solver knobs and contact settings,
     * if one was named, then every {@code --config} entry over them. The trace stores the resulting
     * configuration, so a replay uses it without being told the preset again. A preset leaves the
     * sleep settings alone: they are the scene's, or the {@code --config} entries'.
     */
    Map<String, String> configOverrides() {
        Map<String, String> overrides = new LinkedHashMap<>();
        if (preset != null) {
            Preset p = PresetNames.named(spec, "--preset", preset);
            overrides.put("iterations", Integer.toString(p.iterations()));
            overrides.put("substeps", Integer.toString(p.substeps()));
            overrides.put("integrator", EnumNames.kebab(p.integrator()));
            putContacts(overrides, p.contacts());
        }
        overrides.putAll(oldSpellings().config("--config", config));
        return overrides;
    }

    /** Every contact setting as the {@code --config} entries that ask for it, the soft step's included. */
    static void putContacts(Map<String, String> overrides, ContactSettings contacts) {
        overrides.put("velocityPasses", Integer.toString(contacts.velocityPasses()));
        overrides.put("positionPasses", Integer.toString(contacts.positionPasses()));
        overrides.put("impulseTiming", EnumNames.kebab(contacts.timing()));
        SoftStep soft = contacts.softStep();
        overrides.put("softStep", Boolean.toString(soft.enabled()));
        overrides.put("contactHertz", Double.toString(soft.contactHertz()));
        overrides.put("contactDampingRatio", Double.toString(soft.dampingRatio()));
        overrides.put("pushOutSpeed", Double.toString(soft.pushOutSpeed()));
        overrides.put("relax", Boolean.toString(soft.relax()));
    }

    /** The notices of this run's old spellings, for the scene or level file it reads too. */
    OldSpellingNotices oldSpellings() {
        if (oldSpellings == null) {
            oldSpellings = new OldSpellingNotices(spec);
        }
        return oldSpellings;
    }

    @Option(names = "--state-every", paramLabel = "N", defaultValue = "1",
            description = "Record the state every N updates (the last update always). Default: ${DEFAULT-VALUE}.")
    int stateEvery;

    @Option(names = "--keyframe-every", paramLabel = "N", defaultValue = "" + TraceFormat.DEFAULT_KEYFRAME_EVERY,
            description = "Write a full snapshot every N updates for seeking; 0 for none. Default: ${DEFAULT-VALUE}.")
    int keyframeEvery;

    @Option(names = "--foxglove", description = "Also write the Foxglove channels (/foxglove/scene, /foxglove/level,"
            + " /foxglove/transforms, /foxglove/log) for viewing in Foxglove or Lichtblick.")
    boolean foxglove;

    @Option(names = "--contacts", description = "Also write /contacts: every contact point of every update (its two"
            + " bodies, point, normal, separation, normal and tangent impulse); with --foxglove also the normals as"
            + " arrows on /foxglove/contacts. Format 2 only.")
    boolean contacts;

    @Option(names = "--format-version", paramLabel = "1|2", defaultValue = "" + TraceFormat.VERSION,
            description = "Trace format to write: 2 (Protobuf) or 1 (JSON, for tools that only read version 1)."
                    + " Default: ${DEFAULT-VALUE}.")
    int formatVersion;

    @Option(names = "--compression", paramLabel = "zstd|lz4|none", defaultValue = "zstd",
            description = "Chunk compression. Default: ${DEFAULT-VALUE}.")
    String compression;

    @Option(names = "--compression-level", paramLabel = "N",
            description = "Compression level: zstd -7..22 (default 3), lz4 0 = fast (default) or 1..17. Higher levels give"
                    + " smaller files for more time on the writer thread (the goldens use zstd 19).")
    Integer compressionLevel;

    RecordingOptions options() {
        if (stateEvery < 1) {
            throw new UserInputException("--state-every must be >= 1 update but was " + stateEvery);
        }
        if (keyframeEvery < 0) {
            throw new UserInputException("--keyframe-every must be >= 0 updates (0 = none) but was " + keyframeEvery);
        }
        try {
            return RecordingOptions.defaults().withStateEvery(stateEvery).withKeyframeEvery(keyframeEvery)
                    .withFoxglove(foxglove).withCompression(compression(), level()).withFormatVersion(formatVersion)
                    .withContacts(contacts);
        } catch (IllegalArgumentException e) {
            throw new UserInputException(e.getMessage(), e);
        }
    }

    /** The line {@code record} and {@code sim} end with: what was recorded, its final hash, where it is. */
    static void summary(PrintWriter out, RunInfo run, Recorder.Result result, Path file) {
        out.println("recorded " + run.sourceId() + ": " + result.updates() + " updates ("
                + Durations.seconds(result.updates(), run.config().deltaT()) + " simulated), final hash "
                + DoubleBits.hex64(result.finalHash()) + " -> " + file);
        out.flush();
    }

    private int level() {
        return compressionLevel != null ? compressionLevel : RecordingOptions.defaultLevel(compression());
    }

    private Compression compression() {
        return switch (compression.toLowerCase(Locale.ROOT)) {
            case "zstd" -> Compression.ZSTD;
            case "lz4" -> Compression.LZ4;
            case "none" -> Compression.NONE;
            default -> throw new UserInputException("--compression must be zstd, lz4 or none but was '" + compression + "'");
        };
    }
}
