package spacetow.mcap;

/** A message with its channel and schema ({@code null} for a schemaless channel). */
public record MessageView(Schema schema, Channel channel, Message message) {
}
