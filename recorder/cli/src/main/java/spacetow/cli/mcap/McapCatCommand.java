package spacetow.cli.mcap;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Base64;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import spacetow.cli.DeprecatedSpelling;
import spacetow.cli.ExitCode;
import spacetow.cli.ReadLimitsMixin;
import spacetow.cli.TimeArgument;
import spacetow.cli.UserInputException;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.Message;
import spacetow.mcap.MessageCursor;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.MessageView;

/** {@code spacetow mcap cat FILE}: messages in log-time order, optionally filtered, as text or JSON lines. */
@Command(name = "cat", mixinStandardHelpOptions = true, description = "Print messages in log-time order.")
final class McapCatCommand implements Callable<Integer> {
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final int PREVIEW_BYTES = 10;

    @Parameters(index = "0", paramLabel = "FILE", description = "The MCAP file.")
    Path file;

    @Option(names = "--topics", split = ",", paramLabel = "TOPIC", description = "Only these topics (comma-separated).")
    List<String> topics = new ArrayList<>();

    @Option(names = "--start", paramLabel = "TIME", description = "Only messages with log time >= TIME, with a unit"
            + " (1.5s, 250ms, 1500us, 40ns; a bare number is nanoseconds, deprecated).")
    String start;

    @Option(names = "--end", paramLabel = "TIME", description = "Only messages with log time < TIME, with a unit"
            + " as for --start.")
    String end;

    @Option(names = "--json", description = "One JSON object per message: topic, sequence, log_time, publish_time, "
            + "data (parsed for json channels, base64 otherwise).")
    boolean json;

    @Mixin
    ReadLimitsMixin limits;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        long startTime = start == null ? 0 : nanos("--start", start);
        long endTime = end == null ? MessageQuery.NO_END : nanos("--end", end);
        if (endTime != MessageQuery.NO_END && Long.compareUnsigned(startTime, endTime) > 0) {
            throw new UserInputException("--start " + start + " must not be after --end " + end);
        }
        Set<String> wanted = new LinkedHashSet<>(topics);
        PrintWriter out = spec.commandLine().getOut();
        try (McapIndexedReader reader = CliFiles.openIndexed(file, limits.readOptions())) {
            for (String topic : wanted) {
                if (reader.summary().channels().values().stream().noneMatch(c -> c.topic().equals(topic))) {
                    throw new UserInputException(file + ": no channel with topic " + topic);
                }
            }
            MessageCursor cursor = reader.messages(new MessageQuery(wanted, startTime, endTime));
            for (MessageView view = cursor.next(); view != null; view = cursor.next()) {
                out.println(json ? jsonLine(view) : textLine(view));
            }
        } catch (IOException e) {
            throw CliFiles.error(file, e);
        }
        out.flush();
        return ExitCode.OK;
    }

    /** A log time: with a unit as everywhere else, or (the old spelling) a bare number of nanoseconds. */
    private long nanos(String option, String text) {
        if (!text.isEmpty() && text.chars().allMatch(Character::isDigit)) {
            try {
                long value = Long.parseUnsignedLong(text);
                DeprecatedSpelling.notice(spec, option + " " + text + " (a time without a unit)", option + " " + text
                        + "ns");
                return value;
            } catch (NumberFormatException e) {
                throw new UserInputException(option + " must be a log time in nanoseconds (0.."
                        + Long.toUnsignedString(-1L) + ") but was " + text);
            }
        }
        TimeArgument time = TimeArgument.parseTime(option, text);
        try {
            return time.nanoseconds();
        } catch (ArithmeticException e) {
            throw new UserInputException(option + " " + text + " is beyond the largest log time ("
                    + Long.MAX_VALUE + "ns)");
        }
    }

    /** Like the official CLI: log time, topic, [schema], [first bytes...]. */
    private static String textLine(MessageView view) {
        Message m = view.message();
        StringBuilder line = new StringBuilder();
        line.append(Long.toUnsignedString(m.logTime())).append(' ').append(view.channel().topic()).append(" [")
                .append(view.schema() == null ? "no schema" : view.schema().name()).append("] [");
        int shown = Math.min(PREVIEW_BYTES, m.data().length);
        for (int i = 0; i < shown; i++) {
            line.append(i == 0 ? "" : " ").append(m.data()[i] & 0xFF);
        }
        return line.append(m.data().length > shown ? "...]" : "]").toString();
    }

    private static String jsonLine(MessageView view) throws JsonProcessingException {
        Message m = view.message();
        ObjectNode node = JSON.createObjectNode();
        node.put("topic", view.channel().topic());
        node.put("sequence", m.sequence());
        node.put("log_time", Long.toUnsignedString(m.logTime()));
        node.put("publish_time", Long.toUnsignedString(m.publishTime()));
        JsonNode parsed = "json".equals(view.channel().messageEncoding()) ? parse(m.data()) : null;
        if (parsed != null) {
            node.set("data", parsed);
        } else {
            node.put("data_base64", Base64.getEncoder().encodeToString(m.data()));
        }
        return JSON.writeValueAsString(node);
    }

    private static JsonNode parse(byte[] data) {
        try {
            return JSON.readTree(new String(data, StandardCharsets.UTF_8));
        } catch (JsonProcessingException e) {
            return null;
        }
    }
}
