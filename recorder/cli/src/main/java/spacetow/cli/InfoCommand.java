package spacetow.cli;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.trace.DoubleBits;
import spacetow.trace.TraceOverview;

/** {@code spacetow info}: what a trace holds. */
@Command(name = "info", mixinStandardHelpOptions = true,
        description = "Show a trace's level, updates, simulated duration, events, configuration and versions.")
final class InfoCommand implements Callable<Integer> {
    private static final ObjectMapper MAPPER = new ObjectMapper();

    @Parameters(index = "0", paramLabel = "FILE", description = "Trace (.mcap).")
    Path file;

    @Spec
    CommandSpec spec;

    @Mixin
    ReadLimitsMixin limits;

    @Option(names = "--json", description = "Print the information as JSON (schema spacetow.info/1, docs/golden.md).")
    boolean json;

    static final String SCHEMA = "spacetow.info/1";

    @Override
    public Integer call() throws IOException {
        TraceOverview trace = TraceFiles.overview(file, limits);
        PrintWriter out = spec.commandLine().getOut();
        Map<String, String> run = trace.runMetadata();
        if (json) {
            out.print(JsonText.object(g -> json(g, trace)));
            out.flush();
            return ExitCode.OK;
        }
        line(out, "file", file + " (" + Files.size(file) + " bytes)");
        line(out, "kind", trace.run().kind());
        line(out, "level", trace.run().sourceId() + " (" + trace.run().sourceFile() + ", sha256 "
                + trace.run().sourceSha256() + ")");
        line(out, "updates", Long.toString(trace.updates()) + (trace.parentUpdate() == 0 ? ""
                : " (" + trace.firstUpdate() + ".." + trace.updates() + ": " + (trace.updates() - trace.parentUpdate())
                        + " after its parent's update " + trace.parentUpdate() + ")"));
        if (trace.run().parent() != null) {
            line(out, "branched from", trace.run().parent().file() + " (sha256 " + trace.run().parent().sha256()
                    + ") at update " + trace.run().parent().update() + ", state hash "
                    + DoubleBits.hex64(trace.run().parent().stateHash()));
        }
        line(out, "duration", Durations.seconds(trace.updates(), trace.run().config().deltaT()) + " simulated");
        line(out, "states", trace.states() + " (every " + trace.stateEvery() + " updates)");
        line(out, "keyframes", trace.keyframes() + (trace.keyframeEvery() > 0
                ? " (every " + trace.keyframeEvery() + " updates)" : " (none)"));
        line(out, "events", trace.eventCount() + eventKinds(trace));
        line(out, "config", run.get("world_config"));
        line(out, "seed", run.get("seed"));
        line(out, "input", trace.run().inputSource() + (trace.run().inputSha256().isEmpty() ? ""
                : " (sha256 " + trace.run().inputSha256() + ")"));
        line(out, "format", "version " + run.get("format_version"));
        line(out, "engine", run.get("engine_version"));
        StringBuilder env = new StringBuilder();
        for (Map.Entry<String, String> e : trace.environment().entrySet()) {
            env.append(env.length() == 0 ? "" : ", ").append(e.getKey()).append('=').append(e.getValue());
        }
        line(out, "recorded on", env.toString());
        out.flush();
        return ExitCode.OK;
    }

    private void json(JsonGenerator g, TraceOverview trace) throws IOException {
        Map<String, String> run = trace.runMetadata();
        g.writeStringField("schema", SCHEMA);
        g.writeStringField("file", file.toString());
        g.writeNumberField("bytes", Files.size(file));
        g.writeStringField("kind", trace.run().kind());
        g.writeStringField("level", trace.run().sourceId());
        g.writeStringField("sourceFile", trace.run().sourceFile());
        g.writeStringField("sourceSha256", trace.run().sourceSha256());
        g.writeNumberField("updates", trace.updates());
        if (trace.run().parent() != null) {
            g.writeObjectFieldStart("parent");
            g.writeStringField("file", trace.run().parent().file());
            g.writeStringField("sha256", trace.run().parent().sha256());
            g.writeNumberField("update", trace.run().parent().update());
            g.writeStringField("stateHash", DoubleBits.hex64(trace.run().parent().stateHash()));
            g.writeEndObject();
        }
        g.writeNumberField("seconds", trace.updates() * trace.run().config().deltaT());
        g.writeNumberField("states", trace.states());
        g.writeNumberField("stateEvery", trace.stateEvery());
        g.writeNumberField("keyframes", trace.keyframes());
        g.writeNumberField("keyframeEvery", trace.keyframeEvery());
        g.writeNumberField("events", trace.eventCount());
        g.writeObjectFieldStart("eventKinds");
        for (Map.Entry<String, Integer> e : trace.eventKinds().entrySet()) {
            g.writeNumberField(e.getKey(), e.getValue());
        }
        g.writeEndObject();
        g.writeFieldName("config");
        g.writeTree(MAPPER.readTree(run.getOrDefault("world_config", "{}")));
        g.writeNumberField("seed", trace.run().seed());
        g.writeStringField("input", trace.run().inputSource());
        g.writeStringField("inputSha256", trace.run().inputSha256());
        JsonText.string(g, "formatVersion", run.get("format_version"));
        JsonText.string(g, "engineVersion", run.get("engine_version"));
        g.writeObjectFieldStart("environment");
        for (Map.Entry<String, String> e : new TreeMap<>(trace.environment()).entrySet()) {
            g.writeStringField(e.getKey(), e.getValue());
        }
        g.writeEndObject();
    }

    private static String eventKinds(TraceOverview trace) {
        Map<String, Integer> counts = trace.eventKinds();
        if (counts.isEmpty()) {
            return "";
        }
        StringBuilder sb = new StringBuilder(" (");
        counts.forEach((k, n) -> sb.append(sb.length() == 2 ? "" : ", ").append(k).append(' ').append(n));
        return sb.append(')').toString();
    }

    private static void line(PrintWriter out, String key, String value) {
        out.printf("%-12s %s%n", key + ":", value);
    }
}
