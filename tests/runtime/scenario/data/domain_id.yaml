# Bad input: DDS domain id beyond 232.
transport:
  domain_id: 233
